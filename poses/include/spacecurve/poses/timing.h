#pragma once
/// \file timing.h
/// \brief `--speed V`, `--accel A`: a time for every pose at constant tool speed along the arc length,
/// ramped up and down at the ends (trapezoidal profile, triangular when the path is too short).

#include <vector>

#include "spacecurve/poses/tool_path.h"

namespace spacecurve::poses {

/// \brief Speed in input units per second, acceleration in input units per second squared.
struct TimingConfig {
  double speed = 0.0;  ///< > 0
  double accel = 0.0;  ///< 0: the speed holds from the first pose to the last (no ramp); else > 0
  /// \throws ConfigError unless speed > 0 and accel is 0 or > 0 (both finite).
  void validate() const;
};

/// \brief The times and the profile they follow.
struct TimingResult {
  std::vector<double> t;     ///< seconds, t[0] = 0, one per arc-length value
  double length = 0.0;       ///< s.back() - s.front()
  double duration = 0.0;     ///< t.back()
  double peak_speed = 0.0;   ///< the speed, or less on a triangular profile
  double ramp_length = 0.0;  ///< distance of the speed-up (and of the slow-down); 0 without accel
  bool triangular = false;   ///< the path is too short to reach the speed
};

/// \brief Times at arc lengths `s` (non-decreasing) under the profile: with acceleration A and speed V the
/// ramp covers d = V^2 / (2A); t(x) = sqrt(2x/A) on it, x/V + V/(2A) while cruising, and the mirror image at
/// the end. When 2d exceeds the length L the peak is sqrt(A L), reached half-way (triangular).
/// \throws DataError when s decreases or is not finite.
TimingResult timeAlongArcLength(const std::vector<double>& s, const TimingConfig& config);

/// \brief `path` with `t` filled from its poses' `s`.
ToolPath timePath(const ToolPath& path, const TimingConfig& config);

}  // namespace spacecurve::poses
