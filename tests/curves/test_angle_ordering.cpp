#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/angle_ordering.h"
#include "support/curves_on_cylinder.h"

namespace spacecurve::curves {
namespace {

// Shuffles `truth`; returns the shuffled points and, for each, its index in the truth.
Points3 shuffled(const Points3& truth, std::vector<std::size_t>& truth_index, unsigned seed) {
  truth_index.resize(truth.size());
  std::iota(truth_index.begin(), truth_index.end(), 0);
  std::shuffle(truth_index.begin(), truth_index.end(), std::mt19937(seed));
  Points3 out;
  for (const std::size_t i : truth_index) out.push_back(truth[i]);
  return out;
}

TEST(AngleOrdering, RecoversAShuffledClosedWave) {
  const Points3 truth = test::positions(test::closedWave(45.0, -40.0, 20.0, 2, 52));
  std::vector<std::size_t> truth_index;
  const Points3 points = shuffled(truth, truth_index, 5);
  const CurveOrder order = orderByAngle(points);
  EXPECT_TRUE(order.closed);
  ASSERT_EQ(order.order.size(), truth.size());
  for (std::size_t j = 0; j < truth.size(); ++j) EXPECT_EQ(truth_index[order.order[j]], j);
}

TEST(AngleOrdering, OpenArcAcrossTheBranchCutStartsAfterItsGap) {
  // 240 degrees from 100 to 340 degrees: crosses atan2's cut at 180.
  const Points3 truth = test::positions(test::helix(40.0, 0.0, 100 * M_PI / 180, 340 * M_PI / 180, 30));
  std::vector<std::size_t> truth_index;
  const Points3 points = shuffled(truth, truth_index, 9);
  const CurveOrder order = orderByAngle(points);
  EXPECT_FALSE(order.closed);
  for (std::size_t j = 0; j < truth.size(); ++j) EXPECT_EQ(truth_index[order.order[j]], j);
  AngleOrderingConfig forced;
  forced.closure = Closure::kClosed;
  EXPECT_TRUE(orderByAngle(points, forced).closed);
}

TEST(AngleOrdering, ForcedOpenCutsAClosedCurveAtItsWidestStep) {
  const Points3 truth = test::positions(test::closedWave(45.0, 0.0, 5.0, 1, 20));
  AngleOrderingConfig open;
  open.closure = Closure::kOpen;
  const CurveOrder order = orderByAngle(truth, open);
  EXPECT_FALSE(order.closed);
  EXPECT_EQ(order.order.size(), 20u);
}

TEST(AngleOrdering, RejectsPointsOnTheAxisAndTooFewPoints) {
  EXPECT_THROW(orderByAngle({{1, 0, 0}, {0, 0, 5}, {0, 1, 0}}), DataError);
  EXPECT_THROW(orderByAngle({{1, 0, 0}}), DataError);
  EXPECT_THROW(parseClosure("maybe"), ConfigError);
}

}  // namespace
}  // namespace spacecurve::curves
