#include "spacecurve/poses/tool_frame.h"

#include <cmath>

#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"

namespace spacecurve::poses {

ToolZ parseToolZ(const std::string& name) {
  if (name == "outward") return ToolZ::kOutward;
  if (name == "inward") return ToolZ::kInward;
  throw ConfigError("tool_z", "unknown direction " + echoed(name) + "; expected inward or outward");
}

const char* toString(ToolZ tool_z) { return tool_z == ToolZ::kInward ? "inward" : "outward"; }

void ToolFrameConfig::validate() const {
  if (!std::isfinite(tcp_offset))
    throw ConfigError("tcp_offset", "not a finite number; expected a distance along b");
}

Pose toToolFrame(const Pose& pose, const ToolFrameConfig& config) {
  Pose out = pose;
  out.world_T_tool.translation() += config.tcp_offset * pose.b();
  if (config.tool_z == ToolZ::kInward) {
    // A rotation of pi about the tool's own x axis (k): m -> -m, b -> -b, exactly (no trigonometry).
    out.world_T_tool.linear().col(1) = -pose.m();
    out.world_T_tool.linear().col(2) = -pose.b();
  }
  return out;
}

}  // namespace spacecurve::poses
