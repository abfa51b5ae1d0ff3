#pragma once
/// \file path_spline.h
/// \brief The spline stage of a plan: the path through ordered targets, smoothed for their noise.

#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/cubic_spline3.h"
#include "spacecurve/curves/spline_fitting.h"

namespace spacecurve::curves {

/// PathSplineConfig::smoothing: smooth for the targets' estimated noise.
inline constexpr double kAutoSmoothing = -1.0;

/// What the smoothing weight's being chosen from the same noisy targets adds to the tangent's noise that
/// tangentNoise carries through for a fixed weight: the median over the segments of the noise measured over
/// the noise predicted was 1.07-1.18 (Monte Carlo: circles of 30-150 targets at random spacing, sigma
/// 0.02-0.2, and an open arc, whose first and last 4 segments reached 1.46;
/// tests/curves/test_tangent_noise.cpp). Interpolated targets need none.
inline constexpr double kWeightChoiceNoise = 1.13;

/// \brief Options of fitPathSpline.
struct PathSplineConfig {
  Parameterization parameterization = Parameterization::kCentripetal;  ///< the knots' parameter
  EndCondition end_condition = EndCondition::kNotAKnot;                ///< open curves
  /// kAutoSmoothing: the targets are moved where a smoothing spline for their noise sigma puts them
  /// (smoothForNoise), and the path interpolates them. 0: the path interpolates the targets exactly (the
  /// paper). E > 0: the smoothest natural spline within E of every target (smoothingSpline; dense samples).
  double smoothing = kAutoSmoothing;
  double noise_dimensions = 2.0;  ///< see smoothForNoise
  double max_noise_sigmas = 4.0;  ///< see smoothForNoise
  /// \throws ConfigError for a smoothing that is neither kAutoSmoothing nor finite and >= 0.
  void validate() const;
};

/// \brief The path and what the smoothing did.
struct PathSplineResult {
  curves::CubicSpline3 spline;        ///< the path
  Points3 knots;                      ///< the path's point at each target (the targets when interpolating)
  double lambda = 0.0;                ///< the smoothing weight chosen (0: none)
  double max_target_deviation = 0.0;  ///< largest distance of the path's knot from its target
  double rms_target_deviation = 0.0;  ///< rms distance of the path's knots from their targets
  /// Per knot, the standard deviation per coordinate of the noise left in it (sigma times the smoother's
  /// gain; sigma where the targets are interpolated).
  std::vector<double> knot_noise;
  std::vector<double> knot_bias;  ///< per knot, the smoothing's estimated offset from the curve (0: none)
  /// Per segment, the largest standard deviation (radians) of the path's tangent that the targets' noise
  /// leaves: tangentNoise, times kWeightChoiceNoise when the smoothing's weight was chosen; empty when not
  /// estimated (sigma 0, a smoothing distance E, over 4000 targets).
  std::vector<double> tangent_noise;
  /// Per segment, the largest turn (radians) of the path's tangent by the smoothing's estimated offsets
  /// (tangentBias); empty when not smoothed for the noise or when tangent_noise is empty.
  std::vector<double> tangent_bias;
};

/// \brief The spline stage: `targets` in travel order, `closed` or open, `sigma` the targets' noise per
/// coordinate (used by kAutoSmoothing; 0: interpolate), `parameter` the ordering's arc length for E > 0.
/// \code
///   spacecurve::curves::PathSplineConfig config;          // auto smoothing, not-a-knot ends
///   auto path = spacecurve::curves::fitPathSpline(targets, false, 0.05, config);
/// \endcode
/// \throws ConfigError for a bad config; DataError for too few targets or coincident neighbours.
PathSplineResult fitPathSpline(const Points3& targets, bool closed, double sigma,
                               const PathSplineConfig& config,
                               const std::vector<double>* parameter = nullptr);

}  // namespace spacecurve::curves
