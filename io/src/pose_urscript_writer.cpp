// Universal Robots URScript .script: `movel(p[x, y, z, rx, ry, rz], a=A, v=V)` with the position in metres
// and the rotation vector in radians (poses/rotation_vector.h), V in m/s and A in m/s^2 (URScript's
// defaults 1.2 and 0.25 when --accel or --speed are not given). No blending (r = 0).
#include <fmt/format.h>

#include "pose_writers.h"
#include "spacecurve/poses/rotation_vector.h"

namespace spacecurve::io::detail {

void writeUrScript(std::ostream& out, const poses::ToolPath& path, const ExportConfig& config) {
  const double to_m = poses::lengthScale(config.units, poses::LengthUnit::kMetre);
  const std::string a = config.accel > 0.0 ? fixed(config.accel * to_m, 6) : "1.2";
  const std::string v = config.speed > 0.0 ? fixed(config.speed * to_m, 6) : "0.25";
  out << "def " << config.program_name << "():\n"
      << "  # " << programSummary(path, config, "metres and radians") << "\n"
      << "  # p[x, y, z, rx, ry, rz]: position and rotation vector (axis times angle, angle in [0, pi]) in "
         "the base"
         " frame; set_tcp() to your tool\n";
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const poses::Pose pose = robotPose(path.poses[i], config, to_m);
    const Eigen::Vector3d r = poses::rotationVectorFromMatrix(pose.world_T_tool.linear());
    const Eigen::Vector3d p = pose.position();
    out << fmt::format("  movel(p[{}, {}, {}, {}, {}, {}], a={}, v={})  # {} {}", fixed(p.x(), 10),
                       fixed(p.y(), 10), fixed(p.z(), 10), fixed(r.x(), 10), fixed(r.y(), 10),
                       fixed(r.z(), 10), a, v, poses::toString(path.kinds[i]), i);
    if (path.timed()) out << ", t = " << fixed(path.t[i], 4) << " s";
    out << '\n';
  }
  out << "end\n";
}

}  // namespace spacecurve::io::detail
