#include "spacecurve/poses/units.h"

#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"

namespace spacecurve::poses {

LengthUnit parseLengthUnit(const std::string& name) {
  if (name == "mm") return LengthUnit::kMillimetre;
  if (name == "m") return LengthUnit::kMetre;
  throw ConfigError("units", "unknown unit " + echoed(name) + "; expected mm or m");
}

const char* toString(LengthUnit unit) { return unit == LengthUnit::kMetre ? "m" : "mm"; }

double metresPer(LengthUnit unit) { return unit == LengthUnit::kMetre ? 1.0 : 0.001; }

}  // namespace spacecurve::poses
