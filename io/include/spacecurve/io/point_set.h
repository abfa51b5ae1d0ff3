#pragma once
/// \file point_set.h
/// \brief What a point reader returns: the points plus what it did to get them.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve::io {

/// \brief Points read from one file, in file order.
/// \code
///   spacecurve::io::PointSet set = spacecurve::io::readPoints("samples/seed_table1.tsv");
///   for (std::size_t i = 0; i < set.points.size(); ++i) use(set.points[i], set.groupOf(i));
/// \endcode
struct PointSet {
  Points3 points;  ///< the points' coordinates, in file order
  /// Group of each point: a text file whose header repeats `x y z` (the paper's Table 1 prints two
  /// groups side by side) yields one group per repetition, all of group 0 first. May be empty when
  /// group_count == 1 (every point is in group 0; the readers then skip the index): use groupOf().
  std::vector<std::size_t> group;
  std::size_t group_count = 1;  ///< number of groups (1 for every file but a repeated text header)
  /// Points with a NaN or infinite coordinate that were dropped (holes of organized PCD/PLY clouds).
  std::size_t nan_dropped = 0;
  /// The sensor origin of a PCD file (its VIEWPOINT), when the file states one other than the origin.
  std::optional<Eigen::Vector3d> viewpoint;
  /// The file is an organized cloud (PCD/PLY HEIGHT above 1): a range image, taken from its sensor origin
  /// (`viewpoint`, or the origin of its frame where the file states none).
  bool organized = false;
  /// The file the points came from, as given.
  std::string source;
  /// Per-point attributes, read only with ReadOptions::attributes (`spacecurve convert`); each is empty or
  /// holds one entry per point. Text headers: `nx,ny,nz` or `normal_x,normal_y,normal_z`, `intensity`,
  /// `r,g,b` or `red,green,blue` (0-255); PCD/PLY fields `normal_x..z`, `intensity`, `rgb`/`rgba`.
  Points3 normals;
  std::vector<float> intensity;                  ///< per point: the intensity
  std::vector<std::array<std::uint8_t, 3>> rgb;  ///< per point: the colour, 0-255
  /// With ReadOptions::attributes, a text file's header columns that none of the above reads (`convert`
  /// names them as dropped).
  std::vector<std::string> unread_columns;
  /// The coordinates were stored as float32 (PCD/PLY float fields): text writers then print the shortest
  /// decimal that reads back to the same float, rather than to the same double.
  bool single_precision = false;

  /// The group of point `i`: `group[i]`, or 0 when `group` is empty.
  std::size_t groupOf(std::size_t i) const { return group.empty() ? 0 : group[i]; }
};

}  // namespace spacecurve::io
