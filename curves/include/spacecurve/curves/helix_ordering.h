#pragma once
/// \file helix_ordering.h
/// \brief Ordering points on a helix about a known axis by their unrolled angle: where a gap between
/// targets is longer than the spacing of the turns, no ordering by nearness can tell along from across.

#include <cstddef>
#include <optional>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve::curves {

/// \brief Options of orderAsHelix.
struct HelixOrderingConfig {
  double min_turns = 1.0;  ///< the points must wind at least this often about the axis
  /// Every point's axial distance from the helix h = c * theta + h0 (c from the median slope dh/dtheta of
  /// the first order's steps, refined by least squares over the unrolled angles) must stay within this
  /// fraction of the pitch 2 pi |c|. One outlier that far off keeps the first order (the planner's spike
  /// filter runs after the ordering).
  double max_phase_fraction = 0.2;
};

/// \brief The helix found, or why none was.
struct HelixOrdering {
  std::vector<std::size_t> order;  ///< indices by increasing unrolled angle (counter-clockwise)
  double pitch = 0.0;              ///< axial advance per turn (signed: the axis' direction)
  double turns = 0.0;              ///< how often the points wind about the axis
  double max_phase = 0.0;          ///< largest axial distance of a point from the helix
};

/// \brief Orders `points` along a helix about `axis`, given a first `order` (most of whose steps are right:
/// its steps give the slope of the axial position against the angle, and so the pitch). Each point's
/// turn number is then the one that puts it nearest the helix; the order is by unrolled angle.
/// \returns nullopt when the points are no helix: winding under min_turns, a pitch under 6 median steps'
/// axial span, or a point farther from the helix than max_phase_fraction of the pitch.
std::optional<HelixOrdering> orderAsHelix(const Points3& points, const Axis& axis,
                                          const std::vector<std::size_t>& order,
                                          const HelixOrderingConfig& config = {});

}  // namespace spacecurve::curves
