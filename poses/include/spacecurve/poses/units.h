#pragma once
/// \file units.h
/// \brief Length units of the input (`--units mm|m`) and the conversions robot programs need.

#include <string>

namespace spacecurve::poses {

/// The unit of the input's coordinates; the paper's data are millimetres.
enum class LengthUnit { kMillimetre, kMetre };

/// `mm` or `m`. \throws ConfigError naming `--units` otherwise.
LengthUnit parseLengthUnit(const std::string& name);
const char* toString(LengthUnit unit);  ///< `mm` or `m`

/// Metres in one `unit` (0.001 for millimetres).
double metresPer(LengthUnit unit);

/// The factor that turns a length in `from` into one in `to`.
inline double lengthScale(LengthUnit from, LengthUnit to) { return metresPer(from) / metresPer(to); }

}  // namespace spacecurve::poses
