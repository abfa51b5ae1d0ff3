// plan(): the stages of plan_stages.h, one call each, and the PlannerConfig they are configured from.
#include "spacecurve/planner/planner.h"

#include <cmath>
#include <memory>
#include <string>

#include "spacecurve/common/coordinate_range.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/planner/plan_stages.h"
#include "spacecurve/poses/free_tool_axis.h"

namespace spacecurve::planner {

Method parseMethod(const std::string& name) {
  if (name == "paper") return Method::kPaper;
  if (name == "robust") return Method::kRobust;
  throw ConfigError("method " + echoed(name) + ": expected robust or paper");
}

const char* toString(Method m) { return m == Method::kPaper ? "paper" : "robust"; }

NormalKind parseNormalKind(const std::string& name) {
  if (name == "z-axis") return NormalKind::kZAxis;
  if (name == "cylinder") return NormalKind::kCylinder;
  if (name == "surface") return NormalKind::kSurface;
  throw ConfigError("normal " + echoed(name) + ": expected z-axis, cylinder or surface");
}

const char* toString(NormalKind k) {
  return k == NormalKind::kZAxis ? "z-axis" : k == NormalKind::kCylinder ? "cylinder" : "surface";
}

OrderMethod parseOrderMethod(const std::string& name) {
  if (name == "general") return OrderMethod::kGeneral;
  if (name == "angle") return OrderMethod::kAngle;
  throw ConfigError("order " + echoed(name) + ": expected general or angle");
}

const char* toString(OrderMethod m) { return m == OrderMethod::kAngle ? "angle" : "general"; }

void PlannerConfig::validate() const {
  sampling.validate();
  if (robot) robot->validate();
  sharp_turns.validate();
  curves::PathSplineConfig spline;
  spline.smoothing = smoothingValue();
  spline.validate();
  if (!(max_gap >= 0.0) || !std::isfinite(max_gap))
    throw ConfigError("max_gap must be finite and >= 0 (0: from the evidence)");
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw ConfigError("tolerance must be finite and >= 0 (0: automatic)");
  if (!(max_tangent_error_deg > 0.0 && max_tangent_error_deg < 90.0))
    throw ConfigError("max_tangent_error_deg", "must be in (0, 90) degrees");
  if (!(max_angle_deg >= 0.0 && max_angle_deg < 180.0))
    throw ConfigError("max angle must be in [0, 180) degrees");
  if (normalKind() == NormalKind::kSurface && !surface)
    throw ConfigError("normal", "surface needs a scan; expected `surface` scan.pcd with it");
  if (normalKind() == NormalKind::kCylinder && method == Method::kPaper)
    throw ConfigError("normal", "cylinder needs the recovered axis; expected `method` robust with it");
  if (project_to_surface && normalKind() != NormalKind::kSurface)
    throw ConfigError("project_to_surface",
                      "no surface to project onto; expected `normal` surface (a `surface` scan) with it");
  if (!(outliers.max_sigmas > 0.0) || !std::isfinite(outliers.max_sigmas))
    throw ConfigError("outlier sigmas must be > 0");
  thinning.validate();
  if (!(stray_curve_fraction >= 0.0 && stray_curve_fraction <= 1.0))
    throw ConfigError("stray curve fraction must be in [0, 1]");
  if (!(duplicates.radius >= 0.0) || !std::isfinite(duplicates.radius))
    throw ConfigError("merge radius must be finite and >= 0 (0 = automatic)");
  if (!(duplicates.spacing_fraction > 0.0) || !std::isfinite(duplicates.spacing_fraction))
    throw ConfigError("merge spacing fraction must be > 0");
  if (!(max_closing_gap > 0.0) || !std::isfinite(max_closing_gap))
    throw ConfigError("max closing gap must be > 0");
  if (min_targets < 4) throw ConfigError("min targets must be >= 4");
  cylinder.validate();
  if (scene) clearance.validate();
  approach_retract.validate();
  loop_closing.validate();
  if (timing) timing->validate();
  if (num_threads < 0) throw ConfigError("num_threads must be >= 0 (0: OpenMP's default)");
}

namespace {

constexpr std::size_t kStages = 5;  // for the progress hook: outliers, duplicates, order, spline, poses

// The normal source of the configured kind: eq. (3), radial from the recovered axis, or the scan's fits.
class StageNormals {
 public:
  StageNormals(NormalKind kind, const Axis& axis, const surface::SurfaceNormal* surface)
      : kind_(kind), cylinder_(axis), surface_(surface) {}
  const poses::NormalSource& source() const {
    if (kind_ == NormalKind::kZAxis) return z_;
    if (kind_ == NormalKind::kCylinder) return cylinder_;
    return *surface_;
  }

 private:
  NormalKind kind_;
  poses::ZAxisNormal z_;
  poses::CylinderNormal cylinder_;
  const surface::SurfaceNormal* surface_;
};

void recordInput(const io::PointSet& input, const PlannerConfig& config, PlanReport& report) {
  report.input = input.source;
  report.method = config.method;
  report.points_read = input.points.size();
  report.groups = input.group_count;
  report.nan_dropped = input.nan_dropped;
  report.surface_ignored = config.surface && config.normalKind() != NormalKind::kSurface;
}

// The scan's local surface fits, built once: the outliers, the noise and the poses' normals read them.
std::unique_ptr<surface::SurfaceNormal> surfaceFits(const PlannerConfig& config, PlanReport& report) {
  if (config.normalKind() != NormalKind::kSurface) return nullptr;
  surface::SurfaceNormalConfig fits = config.surface_normals;
  fits.num_threads = config.num_threads;
  report.surface_points = config.surface->size();
  return std::make_unique<surface::SurfaceNormal>(*config.surface, fits);
}

const char* fitStageName(const PlannerConfig& c) {
  return c.method == Method::kRobust && c.normalKind() != NormalKind::kSurface ? "fitting the cylinder"
                                                                               : "removing outliers";
}

const char* poseStageName(const PlannerConfig& c) {
  return c.normalKind() == NormalKind::kSurface ? "surface normals and poses" : "estimating poses";
}

// Tool path, timing and clearance: what the writers export, timed, and the tool against the scene along it.
void planToolPath(const PlannerConfig& config, PlanResult& result) {
  result.path =
      buildToolPath(result.poses, result.report.closed, config.loop_closing, config.approach_retract);
  result.report.loop_closed = result.report.closed && config.loop_closing.close;
  if (config.free_tool_axis) {
    if (config.timing) {
      poses::TimingConfig unlimited = *config.timing;
      unlimited.max_orientation_rate = 0.0;
      result.report.fixed_axis_max_orientation_rate =
          timeToolPath(result.path, unlimited).max_orientation_rate;
    }
    result.path = poses::withFreeToolAxis(result.path);
  }
  if (config.timing) {
    poses::TimingResult timing = timeToolPath(result.path, *config.timing);
    result.path.t = std::move(timing.t);  // one copy of the times: the path's
    result.path.move_speed = std::move(timing.move_speed);
    timing.t.clear();
    timing.move_speed.clear();
    result.report.timing = std::move(timing);
  }
  if (config.robot) checkToolPathRobot(result.path, *config.robot, config.num_threads, result.report);
  if (!config.scene) return;
  clearance::ClearanceConfig clearance = config.clearance;
  clearance.num_threads = config.num_threads;
  checkToolPathClearance(result.path, *config.scene, clearance, result.report);
}

}  // namespace

PlanResult plan(const io::PointSet& input, const PlannerConfig& config) {
  config.validate();
  checkCoordinateRange(input.points);
  if (config.surface) checkCoordinateRange(*config.surface);
  const DefaultThreadsScope threads(config.num_threads);  // the stages whose loops take OpenMP's default
  PlanResult result;
  PlanReport& report = result.report;
  recordInput(input, config, report);
  const std::unique_ptr<surface::SurfaceNormal> surface = surfaceFits(config, report);
  const Points3& points = input.points;

  config.progress(fitStageName(config), 0, kStages);
  FitStageResult fit = fitModel(points, fitStageConfig(config), surface.get(), report);
  const CleanStageConfig clean_config = cleanStageConfig(config);
  const bool dense = clean_config.dense(fit.keptCount(points.size()));
  config.progress(dense ? "thinning the dense points" : "merging duplicates", 1, kStages);
  const CleanStageResult clean =
      cleanTargets(points, std::move(fit.kept), fit.all_kept, fit.residuals, clean_config, report);
  config.progress("ordering the targets", 2, kStages);
  OrderStageResult order = orderTargets(clean.candidates, orderStageConfig(config, fit, dense), report);
  estimateNoise(order, dense, fit.residuals, report);
  std::vector<double>().swap(fit.residuals);
  if (config.orderMethod() == OrderMethod::kGeneral && config.method == Method::kRobust)
    removeSpikes(order, report);
  result.targets = order.targets;

  config.progress("fitting the spline", 3, kStages);
  const curves::PathSplineResult path =
      fitSpline(order, report.noise.sigma, splineStageConfig(config), report);
  config.progress(poseStageName(config), 4, kStages);
  const StageNormals normals(config.normalKind(), fit.axis, surface.get());
  PoseStageResult sampled = samplePoses(path.spline, order.closed, normals.source(), surface.get(),
                                        poseStageConfig(config), report);
  const bool compare_with_eq3 =
      config.method == Method::kRobust && config.normalKind() == NormalKind::kCylinder;
  reportStatistics(path.spline, sampled, order.closed, compare_with_eq3, report);
  report.sharp_turns = poses::findSharpTurns(sampled.frames.poses, sampled.samples, path.spline, order.closed,
                                             report.median_step, config.sharp_turns);
  if (!config.allow_sharp_turns) poses::throwIfSharp(report.sharp_turns);
  result.poses = std::move(sampled.frames.poses);
  planToolPath(config, result);
  config.progress(poseStageName(config), kStages, kStages);
  return result;
}

}  // namespace spacecurve::planner
