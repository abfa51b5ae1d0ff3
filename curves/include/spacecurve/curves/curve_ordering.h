#pragma once
/// \file curve_ordering.h
/// \brief Ordering unordered points along the curve they sample: helices, seams that double back, open
/// curves, uneven spacing, noise; near-linear (exact k-NN on Morton-ordered points, minimum spanning tree).

#include <cstddef>
#include <optional>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/angle_ordering.h"

namespace spacecurve::curves {

/// \brief Options of orderAlongCurve.
struct CurveOrderingConfig {
  Closure closure = Closure::kAuto;
  /// With kAuto, the curve is closed when its two ends are at most this many median steps apart (and at
  /// most a fifth of its length).
  double max_closing_gap = 4.5;
  /// A step longer than this many median neighbour distances separates two curves (gaps up to 4 median
  /// spacings stay inside one curve).
  double max_gap = 8.0;
  /// Several separate curves: keep the one with the most points instead of failing.
  bool keep_largest = false;
  int neighbours = 10;  ///< k of the k-nearest-neighbour graph the spanning tree is built on
  /// When set, travel is counter-clockwise about this axis and a closed curve starts at its smallest angle
  /// (as orderByAngle does); otherwise an open curve starts at the end with the smaller input index.
  std::optional<Axis> axis;
};

/// \brief The ordering, plus what the ordering found about the point set.
struct CurveOrderingResult {
  CurveOrder order;                        ///< indices in travel order, open or closed, steps
  std::vector<double> parameter;           ///< for each ordered point, its arc length along the backbone
  std::vector<std::size_t> curve_sizes;    ///< points of each separate curve found, largest first
  std::size_t dropped = 0;                 ///< points left out (in smaller curves, with keep_largest)
};

/// \brief Orders `points` along the curve they sample.
/// \details Builds the Euclidean minimum spanning tree of the k-nearest-neighbour graph (Kruskal); edges
/// longer than `max_gap` median edges split it into separate curves. The tree's longest path is the
/// curve's backbone (for a closed curve, the loop without its widest step); every other point (noise
/// makes short side branches) is placed by projecting it onto the backbone's local direction at the point
/// where its branch joins. O(n log n).
/// \throws DataError for fewer than 2 points or several separate curves without keep_largest (the message
/// gives their count and sizes); DegenerateError when all points coincide.
CurveOrderingResult orderAlongCurve(const Points3& points, const CurveOrderingConfig& config = {});

}  // namespace spacecurve::curves
