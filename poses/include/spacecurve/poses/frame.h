#pragma once
/// \file frame.h
/// \brief The rotation [k m b] of a pose from a tangent and a normal (eq. 4-5).

#include <Eigen/Core>

namespace spacecurve::poses {

/// \brief A pose rotation and how far the tangent had to turn to make it orthonormal.
struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns k, m, b; det = +1
  double tangent_correction = 0.0;                         ///< angle between the given and the used k, rad
};

/// \brief `b` is kept; `k` becomes its component perpendicular to `b`, normalised; `m = b x k` (eq. 4);
/// the rotation is `[k m b]` (eq. 5).
/// \details A forward difference is a chord, so it is not exactly perpendicular to the surface normal;
/// the correction angle tells by how much it was off. `k` and `b` need not be unit vectors.
/// \throws DataError when `k` is parallel to `b` (no frame can be formed) or either is zero.
Frame frameFromTangentAndNormal(const Eigen::Vector3d& k, const Eigen::Vector3d& b);

}  // namespace spacecurve::poses
