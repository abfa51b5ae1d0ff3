#include "spacecurve/io/pose_csv.h"

#include <array>
#include <charconv>

namespace spacecurve::io {

const char* const kPoseCsvHeader = "index,segment,u,s,x,y,z,kx,ky,kz,mx,my,mz,bx,by,bz,qw,qx,qy,qz";

std::string formatNumber(double value) {
  if (value == 0.0) value = 0.0;  // no "-0"
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), ec == std::errc() ? end : buffer.data());
}

void writePoseCsv(std::ostream& out, const std::vector<poses::Pose>& poses) {
  out << kPoseCsvHeader << '\n';
  std::string row;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const poses::Pose& pose = poses[i];
    row = std::to_string(i) + ',' + std::to_string(pose.segment) + ',' + formatNumber(pose.u) + ',' +
          formatNumber(pose.s);
    const Eigen::Vector3d p = pose.position(), k = pose.k(), m = pose.m(), b = pose.b();
    for (const Eigen::Vector3d* v : {&p, &k, &m, &b})
      for (int c = 0; c < 3; ++c) row += ',' + formatNumber((*v)[c]);
    const Eigen::Quaterniond q = pose.quaternion();
    for (const double c : {q.w(), q.x(), q.y(), q.z()}) row += ',' + formatNumber(c);
    out << row << '\n';
  }
}

}  // namespace spacecurve::io
