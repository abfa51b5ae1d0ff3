#pragma once
/// \file point_reader.h
/// \brief Reading target points from csv/txt/tsv/xyz, pcd and ply files.

#include <string>
#include <string_view>
#include <vector>

#include "spacecurve/common/progress.h"
#include "spacecurve/io/point_set.h"

namespace spacecurve::io {

/// \brief Options of the point readers.
struct ReadOptions {
  /// The three fields that hold x, y, z in a text file: header names (`nx`, `ny`, `nz`) or zero-based
  /// column indices (`3`, `4`, `5`). Empty: the header's `x`, `y`, `z` fields, or the only three columns
  /// of a headerless file. A headerless file with other than three columns needs this.
  std::vector<std::string> columns;
  /// Also read normals, intensity and colour where the file has them (see PointSet); off for planning.
  bool attributes = false;
  /// Called every 65536 rows of a text file ("reading points", rows done, rows); may be empty.
  ProgressHook progress;
};

/// \brief Reads the points of `path`, choosing the reader by extension.
/// \details `.csv`, `.txt`, `.tsv`, `.xyz`: text, fields separated by commas, semicolons, tabs or
/// white space, an optional header row, `#` comment lines; `.pcd` (ascii, binary, binary_compressed) and
/// `.ply` through PCL, non-finite points dropped and counted.
/// \throws InputError (file, line, column, what was expected) for anything it cannot read.
/// \code
///   spacecurve::io::PointSet set = spacecurve::io::readPoints("samples/seed_table1.tsv");
///   // set.points.size() == 62, set.group_count == 2
/// \endcode
PointSet readPoints(const std::string& path, const ReadOptions& options = {});

/// \brief Parses the text of a csv/txt/tsv/xyz file; `name` is used in error messages.
PointSet parseTextPoints(std::string_view text, const std::string& name, const ReadOptions& options = {});

/// \brief Reads a `.pcd` or `.ply` file through PCL (fields `x`, `y`, `z` of type float or double).
PointSet readPclPoints(const std::string& path, const ReadOptions& options = {});

}  // namespace spacecurve::io
