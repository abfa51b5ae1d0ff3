#pragma once
/// \file point_grid.h
/// \brief A uniform grid over `Points3` for k-nearest-neighbour queries near a few places of a large
/// cloud: built in O(N) by a counting sort (no tree), queried by growing shells of cells.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve {

/// \brief Nearest-neighbour queries over a fixed set of points; keeps its own copy, sorted by cell.
/// \details The cell size makes about two points per cell if the cloud filled its bounding box, and is
/// grown until there are at most twice as many cells as points (a flat or thin cloud). Queries are exact:
/// a shell of cells is added until the k-th distance found is within the distance to the unvisited
/// cells. Results are ordered by (distance, index), so they do not depend on the thread count.
class PointGrid {
 public:
  /// One neighbour: its index in the points given, its distance (not squared) and its position.
  struct Neighbour {
    std::size_t index;
    double distance;
    Eigen::Vector3d point;
  };

  /// \throws std::length_error for more than 2^32 - 1 points.
  explicit PointGrid(const Points3& points, int num_threads = 0);

  /// The `k` nearest points to `query`, nearest first (fewer if the grid holds fewer).
  std::vector<Neighbour> nearest(const Eigen::Vector3d& query, std::size_t k) const;

  std::size_t size() const { return points_.size(); }
  const Eigen::Vector3d& lower() const { return lo_; }  ///< bounding box of the points
  const Eigen::Vector3d& upper() const { return hi_; }
  double cellSize() const { return cell_; }

 private:
  std::size_t cellOf(const Eigen::Vector3d& p, int axis) const;

  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  std::size_t dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_;  // per cell (x-major, z fastest) + 1: first slot of the cell
  Points3 points_;                    // sorted by cell, stable
  std::vector<std::uint32_t> index_;  // original index of each slot
};

}  // namespace spacecurve
