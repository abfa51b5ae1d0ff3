#pragma once
/// \file euler_zyx.h
/// \brief KUKA's A, B, C: intrinsic Z-Y'-X'' Euler angles, `R = Rz(A) * Ry(B) * Rx(C)`.

#include <Eigen/Core>

namespace spacecurve::poses {

/// \brief Angles in radians: A in (-pi, pi], B in [-pi/2, pi/2], C in (-pi, pi].
struct EulerZyx {
  double a = 0.0;  ///< about z
  double b = 0.0;  ///< about the new y'
  double c = 0.0;  ///< about the newest x''
};

/// \brief The angles of a rotation matrix, robust at the singularity B = +-90 degrees.
/// \details B = atan2(-r20, hypot(r00, r10)) (well conditioned everywhere); C = atan2(r21, r22); A is then
/// taken from `R * Rx(C)^T * Ry(B)^T`, which is a rotation about z whatever rounding did to C, so the three
/// angles reproduce R to rounding even next to the singularity (where only A - C or A + C is determined).
/// Convention at the singularity: when hypot(r21, r22) < 1e-10 (|B| within 1e-10 rad of 90 degrees)
/// C = 0 and A carries the whole turn.
EulerZyx eulerZyxFromMatrix(const Eigen::Matrix3d& rotation);

}  // namespace spacecurve::poses
