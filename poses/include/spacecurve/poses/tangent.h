#pragma once
/// \file tangent.h
/// \brief The paper's tangent: the normalised forward difference of consecutive discrete points.

#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve::poses {

/// \brief eq. (1)-(2): `k_j = (p_{j+1} - p_j) / |p_{j+1} - p_j|`.
/// \details A closed curve's last point differences towards its first. An open curve's last point has no
/// successor; it takes the backward difference `p_n - p_{n-1}`, the last chord's direction.
/// \throws DataError for fewer than 2 points or two consecutive points at the same place.
Points3 forwardDifferenceTangents(const Points3& positions, bool closed);

}  // namespace spacecurve::poses
