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
class KdTree3 {
 public:
  /// One neighbour: its index in the indexed points and its (not squared) distance.
  struct Neighbour {
    std::size_t index;
    double distance;
  };

  explicit KdTree3(const Points3& points);
  ~KdTree3();
  KdTree3(const KdTree3&) = delete;
  KdTree3& operator=(const KdTree3&) = delete;

  /// The `k` nearest points to `query`, nearest first (fewer if the tree holds fewer).
  std::vector<Neighbour> nearest(const Eigen::Vector3d& query, std::size_t k) const;
  /// All points within `radius` of `query` (inclusive), nearest first.
  std::vector<Neighbour> within(const Eigen::Vector3d& query, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacecurve
