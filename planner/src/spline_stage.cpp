// The spline stage of plan(): the path through (or near) the ordered targets and the adequacy estimate.
#include <algorithm>
#include <string>

#include "spacecurve/common/number_format.h"
#include "spacecurve/planner/plan_stages.h"

namespace spacecurve::planner {
namespace {

// The report's adequacy.tangent_method: the factors in force, or why the tangent was not estimated.
std::string tangentMethod(const curves::AdequacyConfig& adequacy, const curves::PathSplineResult& path) {
  if (path.tangent_noise.empty())
    return "not estimated (no noise sigma, a smoothing distance, or over 4000 targets)";
  const bool weighed = path.lambda > 0.0;
  std::string text = "the targets' noise carried through the ";
  text += weighed ? "smoothing and the spline" : "interpolating spline";
  text += " to the tangent (" + formatNumber(adequacy.tangent_factor) + " standard deviations";
  if (weighed)
    text += ", times " + formatNumber(curves::kWeightChoiceNoise) + " for the weight's choice), plus " +
            formatNumber(adequacy.tangent_bias_factor) + " times the turn by the smoothing's estimated cut";
  else
    text += ")";
  return text + ", plus " + formatNumber(adequacy.tangent_sampling_factor) +
         " times the sampling error's slope (the leave-one-out estimate over the segment's length, its "
         "neighbours' included)";
}

}  // namespace

curves::PathSplineResult fitSpline(const OrderStageResult& order, double noise_sigma,
                                   const SplineStageConfig& config, PlanReport& report) {
  // Section 3.1: cubic spline through the ordered targets (the robust method: through the targets smoothed
  // for their noise, not-a-knot ends; or a smoothing spline near dense samples).
  const curves::PathSplineConfig& spline = config.spline;
  report.parameterization = spline.parameterization;
  report.smoothing = spline.smoothing;
  report.end_condition = spline.end_condition;
  curves::PathSplineResult path = curves::fitPathSpline(order.targets, order.closed, noise_sigma, spline,
                                                        order.parameter.empty() ? nullptr : &order.parameter);
  report.smoothing_lambda = path.lambda;
  report.max_target_deviation = path.max_target_deviation;
  curves::AdequacyConfig adequacy;
  adequacy.tolerance = config.tolerance > 0.0 ? config.tolerance : std::max(3.0 * noise_sigma, 0.1);
  report.adequacy.tolerance = adequacy.tolerance;
  adequacy.max_tangent_deg = config.max_tangent_error_deg;
  report.adequacy.max_tangent_error_deg = adequacy.max_tangent_deg;
  report.adequacy.tangent_estimated = !path.tangent_noise.empty();
  report.adequacy.tangent_method = tangentMethod(adequacy, path);
  report.adequacy.segments = curves::segmentAdequacy(
      path.knots, {spline.parameterization, order.closed, spline.end_condition}, adequacy, &path.knot_noise,
      &path.knot_bias, &path.tangent_noise, &path.tangent_bias);
  for (const auto& a : report.adequacy.segments) {
    report.adequacy.flagged += a.flagged ? 1 : 0;
    report.adequacy.tangent_flagged += a.tangent_flagged ? 1 : 0;
  }
  report.arc_length = path.spline.length();
  return path;
}

}  // namespace spacecurve::planner
