#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/poses/tool_frame.h"
#include "spacecurve/poses/units.h"
#include "support/test_frames.h"

namespace spacecurve::poses {
namespace {

TEST(ToolFrame, InwardIsAHalfTurnAboutKAndTheOffsetRunsAlongB) {
  for (const test::TestFrame& f : test::stressFrames(50)) {
    Pose pose;
    pose.world_T_tool.linear() = f.rotation;
    pose.world_T_tool.translation() = Eigen::Vector3d(10, -20, 30);
    pose.s = 4.5;
    const Pose tool = toToolFrame(pose, {ToolZ::kInward, 2.5});
    const Eigen::Matrix3d expected =
        f.rotation * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_LT((tool.world_T_tool.linear() - expected).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(tool.world_T_tool.linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((tool.position() - (pose.position() + 2.5 * f.rotation.col(2))).norm(), 1e-13);
    EXPECT_EQ(tool.k(), pose.k());  // the direction of travel stays
    EXPECT_EQ(tool.s, 4.5);
    const Pose same = toToolFrame(pose, {});
    EXPECT_TRUE(same.world_T_tool.isApprox(pose.world_T_tool, 0.0));
  }
}

TEST(ToolFrame, ParsesNamesAndUnits) {
  EXPECT_EQ(parseToolZ("inward"), ToolZ::kInward);
  EXPECT_EQ(parseToolZ("outward"), ToolZ::kOutward);
  EXPECT_THROW(parseToolZ("down"), ConfigError);
  EXPECT_EQ(lengthScale(parseLengthUnit("m"), LengthUnit::kMillimetre), 1000.0);
  EXPECT_EQ(lengthScale(parseLengthUnit("mm"), LengthUnit::kMetre), 0.001);
  EXPECT_THROW(parseLengthUnit("cm"), ConfigError);
  EXPECT_THROW((ToolFrameConfig{ToolZ::kOutward, std::nan("")}).validate(), ConfigError);
}

}  // namespace
}  // namespace spacecurve::poses
