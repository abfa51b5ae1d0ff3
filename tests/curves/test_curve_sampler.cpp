#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/curve_sampler.h"
#include "spacecurve/fitting/spline_fitting.h"
#include "support/curves_on_cylinder.h"

namespace spacecurve::curves {
namespace {

TEST(CurveSampler, ClosedCurveGetsNPerSegmentAndDoesNotRepeatItsStart) {
  const Points3 knots = test::positions(test::closedWave(45.0, 0.0, 10.0, 2, 16));
  const CubicSpline3 spline = fitting::interpolateSpline(knots, {fitting::Parameterization::kCentripetal, true});
  const auto samples = sampleSubdivisions(spline, 10);
  ASSERT_EQ(samples.size(), 160u);
  for (std::size_t j = 0; j < samples.size(); ++j) {
    EXPECT_EQ(samples[j].segment, j / 10);
    EXPECT_DOUBLE_EQ(samples[j].u, static_cast<double>(j % 10) / 10);
    if (j % 10 == 0) {
      EXPECT_EQ(samples[j].p, knots[j / 10]);
    }
    if (j > 0) {
      EXPECT_GT(samples[j].s, samples[j - 1].s);
    }
  }
  EXPECT_LT(samples.back().s, spline.length());
  // Arc length by quadrature agrees with a fine polyline.
  double polyline = 0.0;
  for (std::size_t i = 0; i < spline.segmentCount(); ++i)
    for (int k = 0; k < 1000; ++k) polyline += (spline.position(i, (k + 1) / 1000.0) - spline.position(i, k / 1000.0)).norm();
  EXPECT_NEAR(spline.length(), polyline, 1e-4);
}

TEST(CurveSampler, OpenCurveEndsOnItsLastTarget) {
  const Points3 knots = test::positions(test::helix(30.0, 3.0, 0.0, 4.0, 9));
  const CubicSpline3 spline = fitting::interpolateSpline(knots, {});
  const auto samples = sampleSubdivisions(spline, 4);
  ASSERT_EQ(samples.size(), 8u * 4 + 1);
  EXPECT_EQ(samples.back().segment, 8u);
  EXPECT_EQ(samples.back().u, 0.0);
  EXPECT_LT((samples.back().p - knots.back()).norm(), 1e-12);
  EXPECT_NEAR(samples.back().s, spline.length(), 1e-12);
  EXPECT_THROW(sampleSubdivisions(spline, 0), ConfigError);
}

}  // namespace
}  // namespace spacecurve::curves
