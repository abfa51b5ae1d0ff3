#include "spacecurve/poses/approach_retract.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "spacecurve/common/error.h"

namespace spacecurve::poses {

namespace {
void checkDistance(double d, const char* option) {
  if (!std::isfinite(d) || d < 0.0)
    throw ConfigError(option, fmt::format("{} is not a distance; expected a number >= 0 (input units)", d));
}
Pose movedAlongB(const Pose& pose, double distance, double s) {
  Pose out = pose;
  out.world_T_tool.translation() += distance * pose.b();
  out.s = s;
  return out;
}
}  // namespace

void ApproachRetractConfig::validate() const {
  checkDistance(approach, "approach");
  checkDistance(retract, "retract");
}

ToolPath addApproachRetract(const ToolPath& path, const ApproachRetractConfig& config) {
  config.validate();
  ToolPath out;
  if (path.poses.empty()) return out;
  const Pose& first = path.poses.front();
  const Pose& last = path.poses.back();
  if (config.approach > 0.0) {
    out.poses.push_back(movedAlongB(first, config.approach, first.s - config.approach));
    out.kinds.push_back(MoveKind::kApproach);
  }
  out.poses.insert(out.poses.end(), path.poses.begin(), path.poses.end());
  out.kinds.insert(out.kinds.end(), path.kinds.begin(), path.kinds.end());
  if (config.retract > 0.0) {
    out.poses.push_back(movedAlongB(last, config.retract, last.s + config.retract));
    out.kinds.push_back(MoveKind::kRetract);
  }
  return out;
}

}  // namespace spacecurve::poses
