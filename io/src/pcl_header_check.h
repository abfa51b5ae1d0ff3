#pragma once
// Header checks run before PCL's PCD and PLY readers: PCL trusts headers (a garbage or lying header can
// crash it), so every count and size the header states is checked against the file first.

#include <string>

namespace spacecurve::io::detail {

/// Throws InputError (file, line, what was expected) unless `path` has a well-formed PCD header whose
/// point count and sizes agree with the data that follows.
void checkPcdHeader(const std::string& path);

/// The same for a PLY file: `ply` magic, a format, an `element vertex N` with x, y, z, `end_header`, and
/// enough bytes for N binary vertices.
void checkPlyHeader(const std::string& path);

}  // namespace spacecurve::io::detail
