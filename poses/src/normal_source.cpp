#include "spacecurve/poses/normal_source.h"

#include <cmath>

#include "spacecurve/common/error.h"

namespace spacecurve::poses {
namespace {
Eigen::Vector3d unitOrThrow(const Eigen::Vector3d& v, const Eigen::Vector3d& p) {
  const double norm = v.norm();
  if (!(norm > 1e-12 * std::max(1.0, p.norm())))
    throw DataError("point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                    std::to_string(p.z()) + ") lies on the axis; no radial normal is defined there");
  return v / norm;
}
}  // namespace

Eigen::Vector3d ZAxisNormal::normalAt(const Eigen::Vector3d& p) const {
  // eq. (3): b = [b1 0]^T / |[b1 0]^T| with b1 = (x, y), the projection onto XOY.
  return unitOrThrow(Eigen::Vector3d(p.x(), p.y(), 0.0), p);
}

CylinderNormal::CylinderNormal(const Axis& axis) : axis_(axis) {
  const double norm = axis_.direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) throw ConfigError("axis normal: axis direction is zero");
  axis_.direction /= norm;
}

Eigen::Vector3d CylinderNormal::normalAt(const Eigen::Vector3d& p) const {
  // Departs from eq. (3): the projection is onto the plane perpendicular to the recovered axis.
  const Eigen::Vector3d v = p - axis_.point;
  return unitOrThrow(v - v.dot(axis_.direction) * axis_.direction, p);
}

}  // namespace spacecurve::poses
