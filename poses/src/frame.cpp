#include "spacecurve/poses/frame.h"

#include <cmath>

#include <Eigen/Geometry>

#include "spacecurve/common/error.h"

namespace spacecurve::poses {

Frame frameFromTangentAndNormal(const Eigen::Vector3d& k, const Eigen::Vector3d& b) {
  const double k_norm = k.norm(), b_norm = b.norm();
  if (!(k_norm > 0.0) || !(b_norm > 0.0)) throw DataError("frame: tangent or normal is zero");
  const Eigen::Vector3d b_unit = b / b_norm;
  const Eigen::Vector3d k_unit = k / k_norm;
  const Eigen::Vector3d k_perp = k_unit - k_unit.dot(b_unit) * b_unit;
  const double perp_norm = k_perp.norm();
  if (!(perp_norm > 1e-9)) throw DataError("frame: the tangent is parallel to the normal");
  Frame frame;
  const Eigen::Vector3d k_used = k_perp / perp_norm;
  const Eigen::Vector3d m = b_unit.cross(k_used);  // eq. (4)
  frame.rotation.col(0) = k_used;                  // eq. (5): T = [k m b p]
  frame.rotation.col(1) = m.normalized();
  frame.rotation.col(2) = b_unit;
  frame.tangent_correction = std::atan2(k_unit.cross(k_used).norm(), k_unit.dot(k_used));
  return frame;
}

}  // namespace spacecurve::poses
