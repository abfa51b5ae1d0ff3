#include "spacecurve/filters/merge_duplicates.h"

#include <algorithm>
#include <numeric>

#include "spacecurve/common/error.h"
#include "spacecurve/common/kd_tree.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::filters {
namespace {
double spacingWith(const Points3& points, const KdTree3& tree, double min_gap_ratio) {
  std::vector<double> distances;
  distances.reserve(2 * points.size());
  for (const auto& p : points) {
    const auto neighbours = tree.nearest(p, 3);  // itself first
    for (std::size_t j = 1; j < neighbours.size(); ++j) distances.push_back(neighbours[j].distance);
  }
  std::sort(distances.begin(), distances.end());
  // Largest ratio between consecutive sorted distances; exact duplicates (0) count as tiny.
  const double floor = std::max(distances.back(), 1.0) * 1e-12;
  std::size_t split = 0;
  double best_ratio = 0.0;
  for (std::size_t i = 0; i + 1 < distances.size(); ++i) {
    const double ratio = distances[i + 1] / std::max(distances[i], floor);
    if (ratio > best_ratio) {
      best_ratio = ratio;
      split = i + 1;
    }
  }
  if (best_ratio < min_gap_ratio) split = 0;
  return median(std::vector<double>(distances.begin() + static_cast<std::ptrdiff_t>(split), distances.end()));
}
}  // namespace

double estimateTargetSpacing(const Points3& points, double min_gap_ratio) {
  if (points.size() < 2) return 0.0;
  return spacingWith(points, KdTree3(points), min_gap_ratio);
}

double estimateMergeRadius(const Points3& points, double spacing_fraction) {
  return spacing_fraction * estimateTargetSpacing(points);
}

DuplicateMergeResult mergeDuplicates(const Points3& points, const DuplicateMergeConfig& config) {
  if (config.radius < 0.0) throw ConfigError("merge radius must be >= 0 (0 = automatic)");
  if (!(config.spacing_fraction > 0.0)) throw ConfigError("merge spacing fraction must be > 0");
  DuplicateMergeResult result;
  result.radius = config.radius;
  result.radius_automatic = config.radius == 0.0;
  if (points.empty()) return result;
  const KdTree3 tree(points);  // one tree for the spacing and the merge
  if (result.radius_automatic && points.size() >= 2) {
    result.spacing = spacingWith(points, tree, kDuplicateGapRatio);
    result.radius = config.spacing_fraction * result.spacing;
  }

  DisjointSets sets(points.size());
  if (result.radius > 0.0) {
    for (std::size_t i = 0; i < points.size(); ++i)
      for (const auto& n : tree.within(points[i], result.radius)) {
        if (n.index == i || n.distance >= result.radius) continue;  // strictly closer than the radius
        sets.join(i, n.index);
      }
  }
  // Output in order of each cluster's first member; the root is the smallest index of its cluster.
  result.cluster_of.assign(points.size(), 0);
  std::vector<std::size_t> output_of_root(points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t root = sets.find(i);
    if (output_of_root[root] == points.size()) {
      output_of_root[root] = result.clusters.size();
      result.clusters.emplace_back();
    }
    result.cluster_of[i] = output_of_root[root];
    result.clusters[output_of_root[root]].push_back(i);
  }
  result.points.reserve(result.clusters.size());
  for (const auto& members : result.clusters) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::size_t i : members) sum += points[i];
    result.points.push_back(sum / static_cast<double>(members.size()));
  }
  result.merged = points.size() - result.points.size();
  return result;
}

}  // namespace spacecurve::filters
