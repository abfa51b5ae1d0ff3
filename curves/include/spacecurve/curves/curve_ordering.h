#pragma once
/// \file curve_ordering.h
/// \brief Ordering unordered points along the curve they sample: helices, seams that double back, open
/// curves, uneven spacing, noise; near-linear (exact k-NN on Morton-ordered points, minimum spanning tree).

#include <cstddef>
#include <optional>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/angle_ordering.h"
#include "spacecurve/curves/gap_evidence.h"

namespace spacecurve::curves {

/// \brief Options of orderAlongCurve.
struct CurveOrderingConfig {
  /// kAuto: closed when the closing gap is no outlier among the curve's own gaps and closing it continues
  /// both ends (curves::closureEvidence).
  Closure closure = Closure::kAuto;
  /// > 0: a gap longer than this (input units) separates two curves, and no shorter one does. 0: from the
  /// evidence, a gap that is an outlier among the gaps of its curve and whose two sides do not continue
  /// into each other.
  double max_gap = 0.0;
  GapEvidenceConfig evidence;  ///< the tests' false-alarm probability and angles
  /// Several separate curves: keep the one with the most points instead of failing.
  bool keep_largest = false;
  /// A separate piece of fewer points than this (but the largest) is a cluster of stray points: dropped,
  /// counted in `strays`, not a curve. 0: every piece is a curve.
  std::size_t min_curve_points = 0;
  int neighbours = 10;  ///< k of the k-nearest-neighbour graph the spanning tree is built on
  /// When set, travel is counter-clockwise about this axis and a closed curve starts at its smallest angle
  /// (as orderByAngle does); otherwise an open curve starts at the end with the smaller input index.
  std::optional<Axis> axis;
  /// With `axis`: points on a helix about it are ordered by their unrolled angle (orderAsHelix) and the
  /// curve is open, unless the closure is configured closed. Off for dense samples of a band.
  bool unroll_helix = true;
};

/// \brief A gap between two targets: its length and the points on each side.
struct Gap {
  double length = 0.0;                ///< the gap's length
  std::size_t before = 0, after = 0;  ///< kept gaps: positions in the travel order; breaks: caller's indices
  /** \var before
   *  The side before the gap (see after). */
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  /** \var from
   *  The point before the gap. */
  /** \var to
   *  The point after the gap. */
  double outlier_length = 0.0;    ///< the length beyond which it is an outlier (outlierGapLength)
  double continuation_deg = 0.0;  ///< breaks: how far the sides are from continuing (continuationAngleDeg)
};

/// \brief The ordering, plus what the ordering found about the point set.
struct CurveOrderingResult {
  CurveOrder order;                      ///< indices in travel order, open or closed, steps
  std::vector<double> parameter;         ///< for each ordered point, its arc length along the backbone
  std::vector<std::size_t> curve_sizes;  ///< points of each separate curve found, largest first
  std::size_t dropped = 0;               ///< points left out (strays, and smaller curves with keep_largest)
  std::size_t strays = 0;                ///< points of pieces under min_curve_points
  std::vector<Gap> breaks;               ///< the gaps that separate curves, longest first
  std::vector<Gap> largest_gaps;         ///< the kept curve's largest gaps (at most 5), longest first
  ClosureEvidence closure;               ///< why the curve is open or closed
};

/// \brief Orders `points` along the curve they sample.
/// \details Builds the Euclidean minimum spanning tree of the k-nearest-neighbour graph (Kruskal). A tree
/// edge separates two curves when it is an outlier among the edges of the curve it sits in (gap_evidence.h;
/// tested from the longest edge down, on the Kruskal reconstruction tree, so each side's own gaps are the
/// reference) and its two sides do not continue into each other; or, with `max_gap`, when it is longer
/// than that. The tree's longest path is the
/// curve's backbone (for a closed curve, the loop without its widest step); every other point (noise
/// makes short side branches) is placed by projecting it onto the backbone's local direction at the point
/// where its branch joins. O(n log n).
/// \throws DataError for fewer than 2 points or several separate curves without keep_largest (the message
/// gives their count and sizes); DegenerateError when all points coincide.
CurveOrderingResult orderAlongCurve(const Points3& points, const CurveOrderingConfig& config = {});

}  // namespace spacecurve::curves
