// Inputs that fuzzing or the sanitizers found (tests/fuzz/corpus/*/ keeps them as regression inputs) and
// the coordinate range the planner guarantees: each is a typed error or a valid plan, never a crash.
#include <cmath>

#include <gtest/gtest.h>

#include "spacecurve/common/coordinate_range.h"
#include "spacecurve/common/error.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/planner/planner.h"

namespace spacecurve::planner {
namespace {

io::PointSet ring(double radius, int n) {
  io::PointSet set;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    set.points.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.2 * radius * std::sin(3 * a));
  }
  set.group.assign(set.points.size(), 0);
  return set;
}

// 1e308 coordinates: squared distances overflow to inf; the planner says so instead of planning NaNs.
TEST(CoordinateRange, HugeCoordinatesAreADataErrorNotNaNPoses) {
  for (const Method method : {Method::kRobust, Method::kPaper}) {
    PlannerConfig config;
    config.method = method;
    try {
      plan(ring(1e308, 40), config);
      FAIL() << "planned coordinates of 1e308";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("coordinates as large as 1e+308; expected"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(fitting::fitCylinder(ring(2e12, 40).points), DataError);
}

// Just inside the range the same ring plans, and its poses are rigid and finite.
TEST(CoordinateRange, LargeButRepresentableCoordinatesPlan) {
  const PlanResult result = plan(ring(0.5 * kMaxCoordinate, 40));
  ASSERT_EQ(result.poses.size(), 400u);
  for (const auto& pose : result.poses) {
    const Eigen::Matrix3d r = pose.world_T_tool.linear();
    ASSERT_TRUE(r.allFinite() && pose.position().allFinite());
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace spacecurve::planner
