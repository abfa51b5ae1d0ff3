#include <cmath>

#include <gtest/gtest.h>

#include "spacecurve/poses/euler_zyx.h"
#include "support/test_frames.h"

namespace spacecurve::poses {
namespace {

TEST(EulerZyx, ReproducesEveryRotationToRoundingIncludingTheSingularity) {
  for (const test::TestFrame& f : test::stressFrames(5000)) {
    SCOPED_TRACE(f.name);
    const EulerZyx e = eulerZyxFromMatrix(f.rotation);
    ASSERT_TRUE(std::isfinite(e.a) && std::isfinite(e.b) && std::isfinite(e.c));
    EXPECT_LT(test::angleBetween(test::zyx(e.a, e.b, e.c), f.rotation), 1e-13);
    EXPECT_GT(e.a, -M_PI);
    EXPECT_LE(e.a, M_PI);
    EXPECT_LE(std::abs(e.b), M_PI / 2);
    EXPECT_GT(e.c, -M_PI);
    EXPECT_LE(e.c, M_PI);
  }
}

TEST(EulerZyx, RecoversKnownAnglesAwayFromTheSingularity) {
  const EulerZyx e = eulerZyxFromMatrix(test::zyx(0.3, -1.2, 2.9));
  EXPECT_NEAR(e.a, 0.3, 1e-14);
  EXPECT_NEAR(e.b, -1.2, 1e-14);
  EXPECT_NEAR(e.c, 2.9, 1e-14);
}

TEST(EulerZyx, AtBPlusMinus90CIsZeroAndACarriesTheTurn) {
  // At B = +90 only A - C is fixed; at B = -90 only A + C (hand-derived from Rz Ry Rx).
  const EulerZyx up = eulerZyxFromMatrix(test::zyx(0.7, M_PI / 2, -1.1));
  EXPECT_NEAR(up.b, M_PI / 2, 1e-15);
  EXPECT_EQ(up.c, 0.0);
  EXPECT_NEAR(up.a, 0.7 - (-1.1), 1e-12);
  const EulerZyx down = eulerZyxFromMatrix(test::zyx(-2.5, -M_PI / 2, 0.4));
  EXPECT_NEAR(down.b, -M_PI / 2, 1e-15);
  EXPECT_EQ(down.c, 0.0);
  EXPECT_NEAR(down.a, -2.5 + 0.4, 1e-12);
}

}  // namespace
}  // namespace spacecurve::poses
