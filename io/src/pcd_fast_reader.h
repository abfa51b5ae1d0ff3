#pragma once
// A fast path for the common PCD files (DATA ascii or binary, x, y, z of type F): memory-mapped, parsed
// in place, rows in parallel. Anything else, or anything irregular, is left to the checked PCL path.

#include <optional>
#include <string>

#include "spacecurve/io/point_set.h"

namespace spacecurve::io::detail {

/// The points of `path` if it is a regular ascii or binary PCD with float or double x, y, z (count 1)
/// whose header and data agree; std::nullopt otherwise (the caller then reads it through PCL, which
/// reports what is wrong). The result is what the PCL path gives for the same file.
std::optional<PointSet> readPcdFast(const std::string& path);

}  // namespace spacecurve::io::detail
