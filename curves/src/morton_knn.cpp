#include "spacecurve/curves/morton_knn.h"

#include <algorithm>
#include <limits>

#include "spacecurve/common/parallel.h"

namespace spacecurve::curves {

MortonKnn::MortonKnn(const Points3& points) : points_(points) {
  const std::size_t n = points.size();
  std::vector<Box> leaves((n + kLeaf - 1) / kLeaf);
  parallelFor(leaves.size(), 0, [&](std::size_t i) {
    Box& b = leaves[i];
    for (int d = 0; d < 3; ++d) {
      b.lo[d] = std::numeric_limits<double>::infinity();
      b.hi[d] = -std::numeric_limits<double>::infinity();
    }
    for (std::size_t j = i * kLeaf; j < std::min(n, (i + 1) * kLeaf); ++j)
      for (int d = 0; d < 3; ++d) {
        b.lo[d] = std::min(b.lo[d], points[j][d]);
        b.hi[d] = std::max(b.hi[d], points[j][d]);
      }
  });
  levels_.push_back(std::move(leaves));
  while (levels_.back().size() > 1) {
    const std::vector<Box>& below = levels_.back();
    std::vector<Box> up((below.size() + 1) / 2);
    for (std::size_t i = 0; i < up.size(); ++i) {
      up[i] = below[2 * i];
      if (2 * i + 1 < below.size())
        for (int d = 0; d < 3; ++d) {
          up[i].lo[d] = std::min(up[i].lo[d], below[2 * i + 1].lo[d]);
          up[i].hi[d] = std::max(up[i].hi[d], below[2 * i + 1].hi[d]);
        }
    }
    levels_.push_back(std::move(up));
  }
}

// A lower bound of the squared distance of `q` to any point in `b`, rounded as the point distances are
// (same terms, same order, each no larger), so pruning by it never drops a point that ties.
inline double MortonKnn::boxDistance(const Box& b, const Eigen::Vector3d& q) const {
  double sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double diff = q[d] < b.lo[d] ? b.lo[d] - q[d] : (q[d] > b.hi[d] ? q[d] - b.hi[d] : 0.0);
    sum += diff * diff;
  }
  return sum;
}

void MortonKnn::scanLeaf(std::size_t leaf, const Eigen::Vector3d& q, std::size_t k, std::uint32_t* index,
                         double* squared, std::size_t& found) const {
  const std::size_t end = std::min(points_.size(), (leaf + 1) * kLeaf);
  for (std::size_t j = leaf * kLeaf; j < end; ++j) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double diff = q[d] - points_[j][d];
      s += diff * diff;
    }
    const auto id = static_cast<std::uint32_t>(j);
    if (found == k && !(s < squared[k - 1] || (s == squared[k - 1] && id < index[k - 1]))) continue;
    std::size_t at = found < k ? found++ : k - 1;  // insertion into the list sorted by (squared, index)
    while (at > 0 && (squared[at - 1] > s || (squared[at - 1] == s && index[at - 1] > id))) {
      squared[at] = squared[at - 1];
      index[at] = index[at - 1];
      --at;
    }
    squared[at] = s;
    index[at] = id;
  }
}

void MortonKnn::descend(std::size_t level, std::size_t node, const Eigen::Vector3d& q, std::size_t k,
                        std::uint32_t* index, double* squared, std::size_t& found, std::size_t skip) const {
  if (level == 0) {
    if (node != skip) scanLeaf(node, q, k, index, squared, found);
    return;
  }
  const std::vector<Box>& below = levels_[level - 1];
  std::size_t first = 2 * node, second = 2 * node + 1;
  double d_first = boxDistance(below[first], q);
  double d_second = second < below.size() ? boxDistance(below[second], q) : std::numeric_limits<double>::infinity();
  if (d_second < d_first) {
    std::swap(first, second);
    std::swap(d_first, d_second);
  }
  const auto worth = [&](double bound) { return found < k || !(bound > squared[k - 1]); };
  if (worth(d_first)) descend(level - 1, first, q, k, index, squared, found, skip);
  if (d_second < std::numeric_limits<double>::infinity() && worth(d_second))
    descend(level - 1, second, q, k, index, squared, found, skip);
}

std::size_t MortonKnn::nearest(std::uint32_t v, std::size_t k, std::uint32_t* index, double* squared) const {
  k = std::min(k, points_.size());
  if (k == 0) return 0;
  const Eigen::Vector3d q = points_[v];
  std::size_t found = 0;
  const std::size_t leaf = v / kLeaf;
  scanLeaf(leaf, q, k, index, squared, found);
  // The adjacent leaf that is not its sibling next (the sibling comes first in the climb): a tight bound
  // before any box is tested.
  const std::size_t other = (leaf & 1) ? leaf + 1 : leaf - 1;  // not the sibling (leaf ^ 1)
  const bool scanned = other < levels_[0].size();  // leaf - 1 of leaf 0 wraps: out of range
  if (scanned) scanLeaf(other, q, k, index, squared, found);
  // Every other leaf is under exactly one sibling of the path from this leaf to the root.
  for (std::size_t level = 0; level + 1 < levels_.size(); ++level) {
    const std::size_t sibling = (leaf >> level) ^ 1;
    if (sibling >= levels_[level].size()) continue;
    const double bound = boxDistance(levels_[level][sibling], q);
    if (found < k || !(bound > squared[k - 1]))
      descend(level, sibling, q, k, index, squared, found, scanned ? other : levels_[0].size());
  }
  return found;
}

}  // namespace spacecurve::curves
