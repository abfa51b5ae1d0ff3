#pragma once
/// \file gap_evidence.h
/// \brief When is a gap between targets a break, and does a curve close? Evidence that holds for
/// targets at random (uneven) spacing, from the curve's own gap distribution and its end directions.
/// \details Targets dropped at random along a curve leave gaps that are close to exponentially
/// distributed: the largest of n gaps is about ln(n) mean gaps, so no fixed multiple of the median gap
/// tells a gap inside a curve from the space between two curves. Here the gaps of the curve are modelled
/// by a gamma distribution with their own mean and coefficient of variation (shape 1: random spacing;
/// large shape: even spacing), and a gap is an outlier when the largest of that many gaps would exceed it
/// with probability below `alpha`. A second, independent piece of evidence is geometric: whether the two
/// sides of a gap continue into each other (their end directions point along the gap).

#include <cstddef>
#include <optional>
#include <string>

#include "spacecurve/common/types.h"

namespace spacecurve::curves {

/// \brief Running sums of gap lengths; the gamma model of their distribution.
struct GapSums {
  std::size_t count = 0;  ///< gaps added
  double sum = 0.0, sum_squares = 0.0;
  /** \var sum
   *  Sum of the gaps' lengths. */
  /** \var sum_squares
   *  Sum of their squares. */
  /// Adds one gap's length.
  void add(double gap) {
    ++count;
    sum += gap;
    sum_squares += gap * gap;
  }
  /// The sums of both sets of gaps.
  GapSums operator+(const GapSums& o) const {
    return {count + o.count, sum + o.sum, sum_squares + o.sum_squares};
  }
  double mean() const { return count ? sum / static_cast<double>(count) : 0.0; }  ///< Mean gap; 0 for none.
  /// Gamma shape mean^2 / variance, clamped to [0.5, 400] (0.5: a clumped mixture; 1: random; large: even).
  double shape() const;
};

/// \brief Length beyond which one gap is an outlier among `among` gaps (default: `sums.count`) of the
/// distribution `sums` describes: the largest of them exceeds it with probability `alpha` (the gamma
/// upper quantile at alpha / among). 0 when there are no gaps to compare with.
double outlierGapLength(const GapSums& sums, double alpha, std::size_t among = 0);

/// \brief Direction in which a curve leaves through its end point `end`, from points of the curve near
/// it (`near`, the end itself may be among them). Empty when `end` is not an end (points on both sides
/// of it along the local direction) or the points give no direction (fewer than 2 distinct, a blob).
std::optional<Eigen::Vector3d> endDirection(const Eigen::Vector3d& end, const Points3& near);

/// \brief How a gap from end `a` (leaving in direction `da`) to end `b` (leaving in `db`) continues the
/// curve: the larger of the two angles (degrees) between each end's direction and the chord towards the
/// other end; 180 when a direction is unknown.
double continuationAngleDeg(const Eigen::Vector3d& a, const std::optional<Eigen::Vector3d>& da,
                            const Eigen::Vector3d& b, const std::optional<Eigen::Vector3d>& db);

/// \brief Parameters of the evidence, with their defaults.
struct GapEvidenceConfig {
  /// False-alarm probability of the outlier test: a curve at random spacing is split, or a closed loop
  /// opened, by its own largest gap with about this probability.
  double alpha = 0.002;
  /// A gap is an outlier only when it is also this many times the largest other gap (of its sides; of
  /// the open path for the closing gap): evenly spaced targets with a few dropped detections have a
  /// handful of gaps of twice the spacing, which the gamma model alone would call outliers.
  double largest_ratio = 2.5;
  /// Two sides whose end directions are within this angle of the gap between them continue into each
  /// other (one curve with a gap). Degrees.
  double continuation_deg = 60.0;
  /// A closing segment must continue both ends within this angle for a closed curve. Degrees.
  double closing_continuation_deg = 90.0;
  /// On a sparse loop one end's direction, taken over a few steps of a bend, may lag past 90 degrees while
  /// the other continues the closing segment well: the ends continue when the larger angle is within
  /// lenient_continuation_deg and the two average lenient_mean_deg or less (ends a hairpin's way, both just
  /// past 90, do not).
  double lenient_continuation_deg = 100.0;
  double lenient_mean_deg = 85.0;  ///< see lenient_continuation_deg
  /// Where the closing segment continues both ends within smooth_continuation_deg, the closing gap may
  /// reach smooth_gap_ratio times the outlier limit.
  double smooth_continuation_deg = 50.0;
  double smooth_gap_ratio = 1.3;  ///< see smooth_continuation_deg
};

/// \brief The closure decision and its evidence.
struct ClosureEvidence {
  bool closed = false;              ///< the decision
  bool weak = false;                ///< the evidence is near the decision's limit
  double closing_gap = 0.0;         ///< distance between the ends
  double outlier_gap = 0.0;         ///< outlierGapLength of the internal gaps
  double largest_internal = 0.0;    ///< the largest gap inside the open path
  double continuation_deg = 180.0;  ///< of the closing segment (continuationAngleDeg)
  std::string reason;               ///< one sentence: what decided it
};

/// \brief Decides whether an ordered open path of targets closes: the closing gap must not be an outlier
/// among the path's own gaps (`sums`: beyond outlierGapLength and beyond `largest_ratio` times the largest
/// of them), a closing segment must continue both ends (`end_first`, `end_last`: the ends' directions,
/// see endDirection), and the gap must be under a fifth of the length; a smooth continuation lets the gap
/// pass the limit a little (smooth_continuation_deg).
ClosureEvidence closureEvidence(const Eigen::Vector3d& first, const std::optional<Eigen::Vector3d>& end_first,
                                const Eigen::Vector3d& last, const std::optional<Eigen::Vector3d>& end_last,
                                const GapSums& sums, double largest_internal,
                                const GapEvidenceConfig& config = {});

}  // namespace spacecurve::curves
