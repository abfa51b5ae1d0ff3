#include "spacecurve/poses/rotation_vector.h"

#include <cmath>

#include <Eigen/Geometry>

namespace spacecurve::poses {

Eigen::Vector3d rotationVectorFromMatrix(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double sine = q.vec().norm();  // sin(angle / 2)
  if (sine == 0.0) return Eigen::Vector3d::Zero();
  const double angle = 2.0 * std::atan2(sine, q.w());
  Eigen::Vector3d axis = q.vec() / sine;
  if (M_PI - angle < 1e-12) {
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis[largest] < 0.0) axis = -axis;
  }
  return angle * axis;
}

}  // namespace spacecurve::poses
