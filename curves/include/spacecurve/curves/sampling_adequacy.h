#pragma once
/// \file sampling_adequacy.h
/// \brief How far the path between two targets may be from the real curve, given the targets around
/// them: where targets are too sparse for the curve's bends, no spline recovers it.

#include <cstddef>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/spline_fitting.h"

namespace spacecurve::curves {

/// \brief Options of segmentAdequacy.
struct AdequacyConfig {
  /// A segment whose estimate exceeds this is flagged (input units); must be > 0.
  double tolerance = 0.1;
  /// Error of a cubic spline over a gap h grows as h^exponent (4 in the limit of dense targets; less
  /// while the gap is not small against the curve's bends, so 3 keeps the estimate on the safe side).
  double exponent = 3.0;
  /// Targets on each side of a left-out one that the local refit uses.
  int window = 4;
  double guard_factor = 1.0;  ///< the estimate is multiplied by this before it is compared
  /// Floor of the error profile a left-out target sees (see segmentAdequacy): a target next to a
  /// neighbour sees almost none of the gap's error, and its noise would be scaled up without bound.
  double min_profile = 0.15;
  /// The noise left in the knots counts this many of its standard deviations (per coordinate) towards the
  /// estimate: about the 97th percentile of its size across the curve (2 degrees of freedom).
  double noise_factor = 2.65;
  double bias_factor = 1.5;  ///< multiplies the knots' estimated systematic offset
  /// A segment whose tangent estimate exceeds this (degrees) is flagged for its tangent; must be > 0.
  double max_tangent_deg = 3.0;
  /// The tangent's noise (PathSplineResult::tangent_noise) counts this many of its standard deviations
  /// towards the tangent estimate. 4.5 = 3.5 / 0.78: a turn with 2 degrees of freedom exceeds 3.5 of them
  /// with probability exp(-3.5^2 / 2) = 0.22 %, and the noise sigma (the median of 30-200 residuals) is
  /// below 0.78-0.8 of the true one on one layout in 20 (the layout study's 5th percentile, 0.79-0.81 on
  /// each 2,000 seeds). The three tangent factors were chosen together
  /// on a grid over the layout study's seeds 1-12000: the fewest segments flagged that left none adequate
  /// above 3 degrees with the estimates 3 % lower (docs/benchmark_history.md; 3.5, 2.25 and 4, chosen on
  /// seeds 1-4000, left 10 over on 4001-12000).
  double tangent_factor = 4.5;
  /// Multiplies the turn by the smoothing's estimated cut (tangentBias): the residuals smoothed again lose
  /// about half of the cut beside hard bends and at an open curve's ends. 0 leaves the cut out.
  double tangent_bias_factor = 2.5;
  /// Multiplies the sampling error's slope (SegmentAdequacy::tangent_sampling). The size of its error over
  /// the segment's length is the order of the slope: an error peaking at e mid-gap leaves the knots with a
  /// slope of up to 4 e / h (a parabola; 3.1 e / h for the squared profile the distance estimate assumes);
  /// 6 rather than 4, because the leave-one-out estimate falls short beside a gap much longer than its
  /// neighbours. 0 leaves the sampling out.
  double tangent_sampling_factor = 6.0;
  /// \throws ConfigError naming the first parameter that is not finite and > 0 (tolerance, exponent,
  /// guard_factor, max_tangent_deg, tangent_factor) or not finite and >= 0 (tangent_bias_factor,
  /// tangent_sampling_factor).
  void validate() const;
};

/// \brief The estimate for one segment, from target `segment` to the next.
struct SegmentAdequacy {
  double estimate = 0.0;  ///< estimated largest distance of the path from the real curve
  bool flagged = false;   ///< estimate above the tolerance: a target is missing there
  /// Estimated largest turn of the path's tangent from the real curve's by the targets' noise, the
  /// smoothing's cut and the sampling (degrees; 0: not estimated).
  double tangent_deg = 0.0;
  double tangent_noise = 0.0;  ///< its parts: the tangent's noise (standard deviation, radians; tangentNoise)
  double tangent_bias = 0.0;   ///< and the turn by the smoothing's cut (radians; tangentBias)
  bool tangent_flagged = false;  ///< tangent_deg above AdequacyConfig::max_tangent_deg
  /// The third part of tangent_deg, the sampling error's slope: the leave-one-out part of `estimate` over
  /// the segment's length, the largest of this segment and its neighbours (the knots' tangent is shared;
  /// radians).
  double tangent_sampling = 0.0;
  /// Neither flag: the path there is within the tolerance and its tangent within max_tangent_deg.
  bool adequate() const { return !flagged && !tangent_flagged; }
};

/// \brief Leave-one-out distances: for each target, the distance from it to the spline through its
/// neighbours without it (`window` on each side, the configured parameterization and end condition),
/// measured to the nearest point of that spline between the neighbours. Targets at the ends of an open
/// curve have none (0).
std::vector<double> leaveOneOutDistances(const Points3& targets, const SplineFittingConfig& spline,
                                         int window);

/// \brief Per segment (one fewer than targets for an open curve, as many for a closed one): the leave-one-out
/// distance at its two targets, each turned into the largest error over the gap the left-out target leaves
/// (H = h_a + h_b; the target at x = h_a sees 16 (x (H - x) / H^2)^2 of it), then scaled to this segment's
/// own length h by (h / H)^exponent; the larger of the two.
/// `knot_noise` (optional, one per target): the standard deviation of the noise left in each knot; the
/// estimate is then sqrt(e^2 + (noise_factor * max(noise at its two knots))^2).
/// `knot_bias` (optional): the knots' estimated systematic offsets, added as the larger of the two.
/// `tangent_noise` (optional, one per segment, radians; tangentNoise): the tangent estimate is
/// atan(tangent_factor * it + tangent_bias_factor * `tangent_bias` + tangent_sampling_factor * sampling
/// slope) (`tangent_bias`: tangentBias, optional, radians; the slope: SegmentAdequacy::tangent_sampling;
/// both counted only with the noise), flagged above max_tangent_deg. Without `tangent_noise` the tangent is
/// not estimated: tangent_deg 0, never flagged.
std::vector<SegmentAdequacy> segmentAdequacy(const Points3& targets, const SplineFittingConfig& spline,
                                             const AdequacyConfig& config = {},
                                             const std::vector<double>* knot_noise = nullptr,
                                             const std::vector<double>* knot_bias = nullptr,
                                             const std::vector<double>* tangent_noise = nullptr,
                                             const std::vector<double>* tangent_bias = nullptr);

}  // namespace spacecurve::curves
