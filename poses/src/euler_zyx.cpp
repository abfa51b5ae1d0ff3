#include "spacecurve/poses/euler_zyx.h"

#include <cmath>

#include <Eigen/Geometry>

namespace spacecurve::poses {

EulerZyx eulerZyxFromMatrix(const Eigen::Matrix3d& r) {
  EulerZyx e;
  e.b = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double cos_b_abs = std::hypot(r(2, 1), r(2, 2));
  e.c = cos_b_abs < 1e-10 ? 0.0 : std::atan2(r(2, 1), r(2, 2));
  // What is left once the C and B turns are undone is a turn about z.
  const Eigen::Matrix3d rest =
      r * Eigen::AngleAxisd(e.c, Eigen::Vector3d::UnitX()).toRotationMatrix().transpose() *
      Eigen::AngleAxisd(e.b, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose();
  e.a = std::atan2(rest(1, 0), rest(0, 0));
  if (e.a == -M_PI) e.a = M_PI;
  if (e.c == -M_PI) e.c = M_PI;
  return e;
}

}  // namespace spacecurve::poses
