#pragma once
/// \file kd_tree.h
/// \brief A small k-d tree over `Points3` for the PCL-free core (nanoflann behind a pimpl).

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve {

/// \brief Nearest-neighbour queries over a fixed set of points. The points must outlive the tree.
/// \code
///   spacecurve::Points3 points = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
///   spacecurve::KdTree3 tree(points);
///   auto two = tree.nearest({0.9, 0, 0}, 2);   // two[0].index == 1, two[0].distance == 0.1
///   auto near = tree.within({0, 0, 0}, 1.5);   // indices 0 and 1, nearest first
/// \endcode
class KdTree3 {
 public:
  /// One neighbour: its index in the indexed points and its (not squared) distance.
  struct Neighbour {
    std::size_t index;  ///< index in the indexed points
    double distance;    ///< distance, not squared
  };

  /// Indexes `points`, which it refers to and does not copy: they must outlive the tree.
  explicit KdTree3(const Points3& points);
  explicit KdTree3(Points3&&) = delete;  // a temporary would dangle
  ~KdTree3();
  KdTree3(const KdTree3&) = delete;
  KdTree3& operator=(const KdTree3&) = delete;

  /// The `k` nearest points to `query`, nearest first (fewer if the tree holds fewer).
  std::vector<Neighbour> nearest(const Eigen::Vector3d& query, std::size_t k) const;
  /// All points within `radius` of `query` (inclusive), nearest first.
  std::vector<Neighbour> within(const Eigen::Vector3d& query, double radius) const;
  /// The indices of every point within `radius` of `query` (inclusive), in no particular order, into `out`
  /// (cleared first; its capacity is reused, so a caller that keeps `out` allocates nothing per query).
  void indicesWithin(const Eigen::Vector3d& query, double radius, std::vector<std::size_t>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacecurve
