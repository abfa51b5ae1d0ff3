#pragma once
/// \file spline_fitting.h
/// \brief Interpolating cubic splines through ordered target points (the paper's section 3.1).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/cubic_spline3.h"

namespace spacecurve::curves {

/// \brief How the spline's parameter advances from one target to the next.
enum class Parameterization {
  kCentripetal,  ///< by the square root of the chord (Lee 1989; MATLAB's cscvn): no cusps or loops
  kChordLength,  ///< by the chord length
  kUniform,      ///< by one per target
};

/// `centripetal`, `chord` or `uniform`; throws ConfigError otherwise.
Parameterization parseParameterization(const std::string& name);
const char* toString(Parameterization p);  ///< The name parseParameterization() reads.

/// \brief The end conditions of an open spline.
enum class EndCondition {
  /// The first and last two segments are one cubic each (third derivative continuous at the second and
  /// the last but one knot), as MATLAB's `spline`: error O(h^4) up to the ends.
  kNotAKnot,
  /// Zero second derivative at both ends, as MATLAB's cscvn (the paper): an end segment of a bent curve
  /// sits about kappa h^2 / 8 off it.
  kNatural,
};

/// `not-a-knot` or `natural`; throws ConfigError otherwise.
EndCondition parseEndCondition(const std::string& name);
const char* toString(EndCondition e);  ///< The name parseEndCondition() reads.

/// \brief Options of interpolateSpline.
struct SplineFittingConfig {
  Parameterization parameterization = Parameterization::kCentripetal;  ///< the knots' parameter
  /// Closed: periodic (C2 across the closing knot too), the last segment returns to the first point.
  bool closed = false;
  EndCondition end_condition = EndCondition::kNotAKnot;  ///< open curves only
};

/// \brief The knots of `points` in order by `p`: 0, then each chord raised to 0.5 (centripetal), 1 (chord) or
/// 0 (uniform) added in turn, as interpolateSpline places them; `closed` adds the closing chord's knot
/// (n + 1 values). Empty for no points.
std::vector<double> knotParameter(const Points3& points, Parameterization p, bool closed);

/// \brief The C2 cubic spline through `points` in the given order.
/// \details Solves the tridiagonal (open) or cyclic tridiagonal (closed, Sherman-Morrison) system for the
/// second derivatives at the knots, O(n). Needs 2 points (open) or 3 (closed); not-a-knot through 3 points
/// is the parabola through them, through 2 the line.
/// \throws DataError for too few points or two consecutive points at the same place.
curves::CubicSpline3 interpolateSpline(const Points3& points, const SplineFittingConfig& config = {});

/// \brief The same C2 cubic spline through `points` with the knots given: `knots` holds one parameter per
/// point, and for a closed spline the closing knot last (knotParameter's layout), strictly increasing.
/// \details The spline is linear in `points` for fixed knots: interpolating noise (or a unit impulse) at the
/// knots of a path tells how that noise moves the path (tangentNoise).
/// \throws ConfigError for too few points, a wrong number of knots or knots that do not increase.
curves::CubicSpline3 interpolateSplineAt(const Points3& points, std::vector<double> knots,
                                         const SplineFittingConfig& config = {});

/// \brief A cubic smoothing spline (Reinsch 1967) through dense noisy samples in order: the smoothest
/// natural cubic (least integral of |p''|^2) whose values stay within `tolerance` of every sample.
/// \details Minimises sum |y_i - f(t_i)|^2 + lambda * integral |f''|^2 for the largest lambda that keeps
/// max_i |f(t_i) - y_i| <= tolerance (bisection on lambda, each step one banded Cholesky, O(n)). The
/// parameter `t` is `parameter` when given (strictly increasing after ordering, e.g.
/// curves::CurveOrderingResult::parameter), else the chord length of a 7-point moving average of the
/// samples, which noise does not inflate. `closed`: periodic (C2 across the closing knot; sparse LDL^T);
/// its parameter is `parameter` when that has n + 1 values (the closing knot last, as knotParameter gives
/// it), else the chord length around the loop.
/// \throws DataError for fewer than 3 (open) or 4 (closed) samples; ConfigError for a tolerance <= 0.
curves::CubicSpline3 smoothingSpline(const Points3& points, double tolerance,
                                     const std::vector<double>* parameter = nullptr, bool closed = false);

namespace detail {
struct ClosedSmoother;  // the periodic system, factorised (spline_fitting.cpp)
}  // namespace detail

/// \brief The smoother of smoothForNoise, f = H y, for the chord `spans` (one per target interval, around the
/// loop when `closed`) and the weight `lambda` (SmoothedTargets::smoother): applied to any values, or one
/// column at a time (column `i` is the targets' smoothed unit impulse at target `i`, in x; y, z zero).
/// \details H is symmetric, so the noise of f_k is sum_i H_ki e_i, and a linear map of the smoothed targets
/// sees the noise of target i through its image of column i (noise gains, tangentNoise). A closed system is
/// factorised once; an open one is banded, O(n) per column. `lambda` = 0: the impulses themselves
/// (interpolation). smooth() and column() may be called from several threads.
class Smoother {
 public:
  /// \throws ConfigError for lambda < 0 or not finite, or, with lambda > 0, fewer targets than a smoothing
  /// needs (3 open, 4 closed).
  Smoother(std::vector<double> spans, double lambda, bool closed);
  std::size_t targets() const;  ///< one more than the spans when open, as many when closed
  /// H y, one value per target; \throws ConfigError for another count.
  Points3 smooth(const Points3& y) const;
  /// Column `i` of H; \throws ConfigError for `i` out of range.
  Points3 column(std::size_t i) const;

 private:
  std::vector<double> spans_;
  double lambda_ = 0.0;
  bool closed_ = false;
  std::shared_ptr<const detail::ClosedSmoother> closed_system_;
};

/// \brief Noisy targets moved to where a smoothing spline for their noise puts them.
struct SmoothedTargets {
  Points3 points;              ///< one per target, in order
  double lambda = 0.0;         ///< Reinsch's smoothing weight chosen (0: the targets as given)
  double rms_deviation = 0.0;  ///< of the moved targets from the given ones
  double max_deviation = 0.0;  ///< the largest move of a target
  /// Per target, the standard deviation of the noise left in it over sigma (1: none averaged out; empty
  /// when not smoothed, 0 for more than 4000 targets).
  std::vector<double> noise_gain;
  /// Per target, the estimated systematic offset of the smoothed target from the curve (the residuals
  /// smoothed again: where the smoothing cuts a bend); empty when not smoothed.
  std::vector<double> bias;
  /// The same offsets as vectors (y - f smoothed again; `bias` holds their lengths): the direction of the
  /// cut, whose change along the path turns its tangent (tangentBias).
  Points3 bias_offsets;
  /// The smoother that moved them (the chord spans, `lambda`); null when not smoothed. It gives the noise
  /// and the offsets above, and the columns tangentNoise carries to the tangent.
  std::shared_ptr<const Smoother> smoother;
};

/// \brief The targets smoothed for isotropic noise of standard deviation `sigma` per coordinate.
/// \details Reinsch's choice of the weight (1967): the largest lambda whose residual stays within the noise,
/// sum |f_i - y_i|^2 <= n * `dimensions` * sigma^2 (2 by default: noise along the curve only slides a target
/// along it), and no target moved more than `max_sigmas` sigma (a global weight would otherwise cut the
/// corners of sparse sharp bends, where the residual of the many straight stretches leaves room);
/// parameter by chord length (around the loop when `closed`). A path through the smoothed targets
/// (interpolateSpline) then has the end conditions of the caller's choice, which the smoothing spline itself
/// (natural) has not. sigma = 0 or fewer than 4 targets: the targets as given.
SmoothedTargets smoothForNoise(const Points3& points, double sigma, bool closed, double dimensions = 2.0,
                               double max_sigmas = 4.0);

/// \brief The spline of SplineFitting: interpolating (interpolateSpline, by `parameterization`, centripetal
/// when unset) or, with `smoothing` > 0, a smoothing spline within that distance of the points
/// (smoothingSpline), its parameter the knots of `parameterization` when set (knotParameter), else
/// smoothingSpline's default. \throws DataError, ConfigError as interpolateSpline and smoothingSpline.
curves::CubicSpline3 fitSpline(const Points3& points, bool closed,
                               std::optional<Parameterization> parameterization, double smoothing = 0.0);

}  // namespace spacecurve::curves
