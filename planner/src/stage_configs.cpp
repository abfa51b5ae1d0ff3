// Each stage's config from the PlannerConfig, as plan() fills them: the method's defaults resolved and the
// one thread count given to every stage.
#include "spacecurve/planner/plan_stages.h"

namespace spacecurve::planner {

FitStageConfig fitStageConfig(const PlannerConfig& config) {
  FitStageConfig out;
  out.method = config.method;
  out.normal = config.normalKind();
  out.cylinder = config.cylinder;
  out.cylinder.num_threads = config.num_threads;
  out.outliers = config.outliers;
  out.dense_points = config.dense_points;
  return out;
}

CleanStageConfig cleanStageConfig(const PlannerConfig& config) {
  CleanStageConfig out;
  out.duplicates = config.duplicates;
  out.dense_points = config.dense_points;
  out.thinning = config.thinning;
  out.stray_curve_fraction = config.stray_curve_fraction;
  out.min_targets = config.min_targets;
  return out;
}

OrderStageConfig orderStageConfig(const PlannerConfig& config, const FitStageResult& fit, bool dense) {
  OrderStageConfig out;
  out.method = config.orderMethod();
  out.closure = config.closure;
  out.max_closing_gap = config.max_closing_gap;
  out.largest_curve = config.largest_curve;
  out.max_gap = config.max_gap;
  out.min_targets = config.min_targets;
  out.axis = fit.axis;
  out.has_axis = fit.has_axis;
  out.dense = dense;
  out.stray_curve_fraction = config.stray_curve_fraction;
  return out;
}

SplineStageConfig splineStageConfig(const PlannerConfig& config) {
  SplineStageConfig out;
  out.spline.parameterization = config.parameterizationKind();
  out.spline.end_condition = config.endCondition();
  out.spline.smoothing = config.smoothingValue();
  out.tolerance = config.tolerance;
  out.max_tangent_error_deg = config.max_tangent_error_deg;
  return out;
}

PoseStageConfig poseStageConfig(const PlannerConfig& config) {
  PoseStageConfig out;
  out.sampling = config.sampling;
  out.max_angle_deg = config.max_angle_deg;
  out.tangent = config.tangentMethod();
  out.project_to_surface = config.project_to_surface;
  return out;
}

}  // namespace spacecurve::planner
