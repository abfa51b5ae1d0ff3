#include <random>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/filters/merge_duplicates.h"

namespace spacecurve::filters {
namespace {

// Distinct targets on a 10 x 10 grid with spacing 10; `duplicated` of them seen twice, 0.05-0.4 apart.
struct Scene {
  Points3 points;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  Points3 centroids;  // of each pair
};

Scene gridWithDuplicates(std::size_t duplicated, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(0.05, 0.4), jitter(-0.5, 0.5);
  Scene scene;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) scene.points.emplace_back(10.0 * i + jitter(rng), 10.0 * j + jitter(rng), 0.0);
  for (std::size_t d = 0; d < duplicated; ++d) {
    const std::size_t original = (d * 37) % 100;
    const Eigen::Vector3d direction = Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)).normalized();
    scene.pairs.emplace_back(original, scene.points.size());
    scene.points.push_back(scene.points[original] + offset(rng) * direction);
    scene.centroids.push_back(0.5 * (scene.points[original] + scene.points.back()));
  }
  return scene;
}

TEST(MergeDuplicates, SpacingIsTheDistinctTargetSpacing) {
  for (const std::size_t duplicated : {0u, 9u, 50u, 100u}) {  // 100: every target seen twice
    const Scene scene = gridWithDuplicates(duplicated, 7);
    const double spacing = estimateTargetSpacing(scene.points);
    EXPECT_GT(spacing, 9.0) << duplicated;
    EXPECT_LT(spacing, 11.0) << duplicated;
  }
}

TEST(MergeDuplicates, MergesExactlyThePairsIntoTheirCentroids) {
  const Scene scene = gridWithDuplicates(9, 3);
  const DuplicateMergeResult result = mergeDuplicates(scene.points);
  EXPECT_TRUE(result.radius_automatic);
  EXPECT_GT(result.radius, 0.4);
  EXPECT_LT(result.radius, 5.0);
  EXPECT_EQ(result.merged, 9u);
  ASSERT_EQ(result.points.size(), 100u);
  for (std::size_t d = 0; d < scene.pairs.size(); ++d) {
    const auto [a, b] = scene.pairs[d];
    ASSERT_EQ(result.cluster_of[a], result.cluster_of[b]);
    EXPECT_LT((result.points[result.cluster_of[a]] - scene.centroids[d]).norm(), 1e-12);
  }
  for (std::size_t i = 0; i < 100; ++i)
    if (result.clusters[result.cluster_of[i]].size() == 1) {
      EXPECT_EQ(result.points[result.cluster_of[i]], scene.points[i]);
    }
}

TEST(MergeDuplicates, FixedRadiusAndEdgeCases) {
  EXPECT_TRUE(mergeDuplicates({}).points.empty());
  const Points3 one{{1, 2, 3}};
  EXPECT_EQ(mergeDuplicates(one).points, one);
  const Points3 same(5, Eigen::Vector3d(1, 1, 1));
  DuplicateMergeConfig fixed;
  fixed.radius = 0.1;
  const auto merged = mergeDuplicates(same, fixed);
  EXPECT_EQ(merged.points.size(), 1u);
  EXPECT_EQ(merged.merged, 4u);
  fixed.radius = -1;
  EXPECT_THROW(mergeDuplicates(same, fixed), ConfigError);
}

}  // namespace
}  // namespace spacecurve::filters
