#include <cmath>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/poses/approach_retract.h"

namespace spacecurve::poses {
namespace {

// Poses on a helix on a cylinder of radius 40 about z, with b radial (out of the material).
std::vector<Pose> helixPoses() {
  std::vector<Pose> out;
  for (int i = 0; i < 30; ++i) {
    const double phi = 0.1 * i;
    const Eigen::Vector3d b(std::cos(phi), std::sin(phi), 0);
    const Eigen::Vector3d k = Eigen::Vector3d(-40 * std::sin(phi), 40 * std::cos(phi), 5).normalized();
    Pose pose;
    pose.world_T_tool.linear() << k, b.cross(k), b;
    pose.world_T_tool.translation() = 40 * b + Eigen::Vector3d(0, 0, 5 * phi);
    pose.segment = static_cast<std::size_t>(i / 10);
    pose.u = 0.1 * (i % 10);
    pose.s = phi * std::hypot(40.0, 5.0);
    out.push_back(pose);
  }
  return out;
}

TEST(ApproachRetract, AddsPosesAlongTheOutwardNormalWithTheSameOrientation) {
  const std::vector<Pose> planned = helixPoses();
  const ToolPath path = addApproachRetract(ToolPath::fromPoses(planned), {15.0, 25.0});
  ASSERT_EQ(path.poses.size(), planned.size() + 2);
  EXPECT_EQ(path.kinds.front(), MoveKind::kApproach);
  EXPECT_EQ(path.kinds.back(), MoveKind::kRetract);
  for (std::size_t i = 1; i + 1 < path.poses.size(); ++i) EXPECT_EQ(path.kinds[i], MoveKind::kPath);
  const Pose& in = path.poses.front();
  const Pose& out = path.poses.back();
  // Radially out from the axis: radius 40 + D, same height, same rotation.
  EXPECT_NEAR(in.position().head<2>().norm(), 55.0, 1e-12);
  EXPECT_NEAR(in.position().z(), planned.front().position().z(), 1e-12);
  EXPECT_NEAR(out.position().head<2>().norm(), 65.0, 1e-12);
  EXPECT_NEAR(out.position().z(), planned.back().position().z(), 1e-12);
  EXPECT_TRUE(in.world_T_tool.linear().isApprox(planned.front().world_T_tool.linear(), 0.0));
  EXPECT_TRUE(out.world_T_tool.linear().isApprox(planned.back().world_T_tool.linear(), 0.0));
  // s runs along the whole motion: -D before, last + D after.
  EXPECT_EQ(in.s, -15.0);
  EXPECT_NEAR(out.s, planned.back().s + 25.0, 1e-12);
}

TEST(ApproachRetract, ZeroAddsNothingEmptyStaysEmptyNegativeIsAnError) {
  const std::vector<Pose> planned = helixPoses();
  const ToolPath same = addApproachRetract(ToolPath::fromPoses(planned), {});
  EXPECT_EQ(same.poses.size(), planned.size());
  EXPECT_FALSE(same.hasExtraMoves());
  const ToolPath only_retract = addApproachRetract(ToolPath::fromPoses(planned), {0.0, 3.0});
  EXPECT_EQ(only_retract.kinds.front(), MoveKind::kPath);
  EXPECT_EQ(only_retract.kinds.back(), MoveKind::kRetract);
  EXPECT_TRUE(addApproachRetract(ToolPath{}, {5.0, 5.0}).poses.empty());
  EXPECT_THROW(addApproachRetract(ToolPath::fromPoses(planned), {-1.0, 0.0}), ConfigError);
  EXPECT_THROW(addApproachRetract(ToolPath::fromPoses(planned), {0.0, std::nan("")}), ConfigError);
}

}  // namespace
}  // namespace spacecurve::poses
