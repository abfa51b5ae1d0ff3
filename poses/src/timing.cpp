#include "spacecurve/poses/timing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "spacecurve/common/error.h"

namespace spacecurve::poses {

void TimingConfig::validate() const {
  if (!std::isfinite(speed) || speed <= 0.0)
    throw ConfigError("speed", fmt::format("{} is not a speed; expected a number > 0 (input units per second)", speed));
  if (!std::isfinite(accel) || accel < 0.0)
    throw ConfigError("accel",
                      fmt::format("{} is not an acceleration; expected a number > 0 (input units per second squared)", accel));
}

TimingResult timeAlongArcLength(const std::vector<double>& s, const TimingConfig& config) {
  config.validate();
  TimingResult r;
  if (s.empty()) return r;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s[i]) || (i > 0 && s[i] < s[i - 1]))
      throw DataError("timing: arc length decreases or is not finite at pose " + std::to_string(i) +
                      "; expected s non-decreasing along the path");
  r.length = s.back() - s.front();
  const double v = config.speed, a = config.accel;
  r.peak_speed = v;
  if (r.length == 0.0) {  // one pose, or all at the same place: no motion, no time
    r.t.assign(s.size(), 0.0);
    return r;
  }
  double ramp_time = 0.0;
  if (a > 0.0) {
    r.ramp_length = v * v / (2.0 * a);
    if (2.0 * r.ramp_length > r.length) {  // never reaches v: accelerate to half-way, then brake
      r.triangular = true;
      r.ramp_length = 0.5 * r.length;
      r.peak_speed = std::sqrt(a * r.length);
    }
    ramp_time = r.peak_speed / a;
  }
  r.duration = a > 0.0 ? 2.0 * ramp_time + (r.length - 2.0 * r.ramp_length) / r.peak_speed : r.length / v;
  r.t.reserve(s.size());
  for (const double si : s) {
    const double x = si - s.front();
    double t;
    if (a == 0.0) {
      t = x / v;
    } else if (x < r.ramp_length) {
      t = std::sqrt(2.0 * x / a);
    } else if (x <= r.length - r.ramp_length) {
      t = ramp_time + (x - r.ramp_length) / r.peak_speed;
    } else {
      t = r.duration - std::sqrt(2.0 * std::max(0.0, r.length - x) / a);
    }
    r.t.push_back(t);
  }
  return r;
}

ToolPath timePath(const ToolPath& path, const TimingConfig& config) {
  std::vector<double> s;
  s.reserve(path.poses.size());
  for (const Pose& pose : path.poses) s.push_back(pose.s);
  ToolPath out = path;
  out.t = timeAlongArcLength(s, config).t;
  return out;
}

}  // namespace spacecurve::poses
