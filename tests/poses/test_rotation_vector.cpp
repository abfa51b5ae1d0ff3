#include <cmath>

#include <gtest/gtest.h>

#include "spacecurve/poses/rotation_vector.h"
#include "support/test_frames.h"

namespace spacecurve::poses {
namespace {

Eigen::Matrix3d fromVector(const Eigen::Vector3d& r) {
  return r.norm() == 0.0 ? Eigen::Matrix3d::Identity()
                         : Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
}

TEST(RotationVector, ReproducesEveryRotationWithAnAngleUpToPi) {
  for (const test::TestFrame& f : test::stressFrames(5000)) {
    SCOPED_TRACE(f.name);
    const Eigen::Vector3d r = rotationVectorFromMatrix(f.rotation);
    ASSERT_TRUE(r.allFinite());
    EXPECT_LE(r.norm(), M_PI + 1e-15);
    EXPECT_LT(test::angleBetween(fromVector(r), f.rotation), 1e-13);
  }
}

TEST(RotationVector, KnownAxesAndAnglesNearAndAtPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, 2, -3).normalized();
  // pi - 1e-9: unique, the axis as given.
  const Eigen::Vector3d near =
      rotationVectorFromMatrix(Eigen::AngleAxisd(M_PI - 1e-9, axis).toRotationMatrix());
  EXPECT_LT((near - (M_PI - 1e-9) * axis).norm(), 1e-12);
  // pi exactly: +-axis are the same turn; the convention makes the largest component (z here) positive.
  for (const Eigen::Vector3d& a : {axis, Eigen::Vector3d(-axis)}) {
    const Eigen::Vector3d at = rotationVectorFromMatrix(Eigen::AngleAxisd(M_PI, a).toRotationMatrix());
    EXPECT_LT((at - M_PI * Eigen::Vector3d(1, -2, 3).normalized()).norm(), 1e-12);
  }
  EXPECT_LT((rotationVectorFromMatrix(Eigen::Vector3d(1, -1, -1).asDiagonal()) - Eigen::Vector3d(M_PI, 0, 0))
                .norm(),
            1e-15);
  EXPECT_EQ(rotationVectorFromMatrix(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
  const Eigen::Vector3d tiny = rotationVectorFromMatrix(Eigen::AngleAxisd(1e-9, axis).toRotationMatrix());
  EXPECT_LT((tiny - 1e-9 * axis).norm(), 1e-20);
}

}  // namespace
}  // namespace spacecurve::poses
