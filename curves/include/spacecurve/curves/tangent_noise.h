#pragma once
/// \file tangent_noise.h
/// \brief How far the targets' noise turns the path's tangent, segment by segment: the poses' `k` (eq. 1-2)
/// inherit it, and between close targets it is what limits them.

#include <cstddef>
#include <vector>

#include "spacecurve/curves/cubic_spline3.h"
#include "spacecurve/curves/spline_fitting.h"

namespace spacecurve::curves {

/// \brief Per segment of `path`, the largest standard deviation (radians, in each direction across the path)
/// of its unit tangent that isotropic noise of `sigma` per coordinate in the targets leaves, over u = 0, 1/4,
/// ..., 1 of the segment.
/// \details `path` interpolates the smoothed targets (fitPathSpline) with the end conditions of
/// `interpolation` (its closure is the path's); `smoother` is the one that moved them
/// (SmoothedTargets::smoother; null: the targets are interpolated as given). For fixed knots the
/// path is linear in the knots (interpolateSplineAt) and the knots in the targets (Smoother::column), so the
/// noise of p'(t) per coordinate is sigma sqrt(sum_i d_i(t)^2), d_i(t) the derivative of the path's spline
/// through the smoother's column i; over the speed |p'(t)| it is the tangent's turn (small angles). The
/// noise's effect on the knots' parameter is of second order and left out. Unlike the knots' noise, this
/// keeps the correlation of neighbouring knots: two close targets smoothed together move together, and
/// only what differs between them turns the tangent. O(n^2) for n targets: empty for sigma = 0 or more than
/// `max_targets` targets.
/// \throws ConfigError for a smoother of another number of targets.
std::vector<double> tangentNoise(const CubicSpline3& path, const SplineFittingConfig& interpolation,
                                 const Smoother* smoother, double sigma, std::size_t max_targets = 4000);

/// \brief Per segment of `path`, the largest turn (radians) of its tangent that the knots' systematic
/// offsets `offsets` (one per knot, SmoothedTargets::bias_offsets: where the smoothing cuts a bend) give it,
/// over u = 0, 1/4, ..., 1: the part of the derivative of the spline through the offsets (the path's knots
/// and `interpolation`'s end conditions) across the path, over the path's speed. An offset that changes
/// along the path tilts it even where the offset itself is small: beside a cut bend. The offsets are the cut
/// smoothed once more, so the estimate finds where the turn is but spreads it: next to a bend cut hard it
/// was 2-8 times below the turn (an ellipse's ends, tests/curves/test_tangent_noise.cpp), where the
/// position estimate already flags the cut itself. Empty for no offsets.
/// \throws ConfigError for offsets not one per knot.
std::vector<double> tangentBias(const CubicSpline3& path, const SplineFittingConfig& interpolation,
                                const Points3& offsets);

}  // namespace spacecurve::curves
