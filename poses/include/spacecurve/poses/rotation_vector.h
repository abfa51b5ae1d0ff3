#pragma once
/// \file rotation_vector.h
/// \brief Universal Robots' rotation vector: the axis times the angle, in radians.

#include <Eigen/Core>

namespace spacecurve::poses {

/// \brief The rotation vector `angle * axis` of a rotation matrix, with the angle in [0, pi].
/// \details Computed through the unit quaternion (Shepperd's method, robust near pi) with w >= 0 and
/// angle = 2 atan2(|v|, w), so it is well conditioned for every angle. At the two-valued end, when the
/// angle is within 1e-12 rad of pi, the sign is chosen so that the component of largest magnitude is
/// positive (both signs mean the same rotation; this picks one consistently).
Eigen::Vector3d rotationVectorFromMatrix(const Eigen::Matrix3d& rotation);

}  // namespace spacecurve::poses
