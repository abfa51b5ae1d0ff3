#pragma once
/// \file plan_stages.h
/// \brief The stages plan() runs, in order, each a function with its own config and result: fit, clean,
/// order (with the noise estimate and the spikes), spline, sample and frames, report, tool path, timing,
/// clearance.
/// \details plan() (planner.cpp) is the reference composition: it fills each stage's config from the
/// PlannerConfig (the `*Config(const PlannerConfig&)` functions below) and passes each result on. Every
/// stage records what it did in the PlanReport it is given, in the fields reportToJson writes (the JSON keys
/// are the contract; see planner.h). A C++ user may run the stages one by one, e.g. to look at the ordered
/// targets before the spline, or to export a tool path of poses planned elsewhere.
/// \code
///   using namespace spacecurve::planner;
///   PlanReport report;
///   FitStageResult fit = fitModel(points, fitStageConfig(config), nullptr, report);
///   CleanStageResult clean = cleanTargets(points, std::move(fit.kept), fit.all_kept, fit.residuals,
///                                         cleanStageConfig(config), report);
///   OrderStageResult order = orderTargets(clean.candidates, orderStageConfig(config, fit, clean.dense),
///   report);
///   ...
/// \endcode

#include <cstddef>
#include <optional>
#include <vector>

#include "spacecurve/planner/planner.h"

namespace spacecurve::planner {

/// Two measurements of one target lie within this many noise sigmas (per coordinate) of each other (99 %):
/// the clean stage merges targets closer than that, and the order stage's spikes stand farther off.
inline constexpr double kNoiseMergeSigmas = 5.0;

// ---- fit: the model the points lie on, and the points off it (the outliers) ----

/// \brief kPaper: the radial rule about `outliers.axis`; kRobust: the recovered cylinder; kSurface
/// (any method but kPaper): distances to the scan's local fits.
struct FitStageConfig {
  Method method = Method::kRobust;            ///< kRobust: fit the cylinder; kPaper: the radial rule about z
  NormalKind normal = NormalKind::kCylinder;  ///< PlannerConfig::normalKind()
  fitting::CylinderFitConfig cylinder;        ///< kRobust
  filters::RadialOutlierConfig outliers;      ///< kPaper
  /// kSurface: more points than this are kept as measured (a local fit per point would cost more than the
  /// plan).
  std::size_t dense_points = 200000;
};

/// \brief The kept points and the model's axis and residuals.
struct FitStageResult {
  std::vector<std::size_t> kept;  ///< input indices of the points kept, ascending (empty with all_kept)
  bool all_kept = false;          ///< kSurface, dense input: every point, without an index list
  Axis axis = Axis::z();          ///< kPaper: the rule's axis; kRobust: the recovered one; kSurface: z
  bool has_axis = true;           ///< false with surface normals: the general ordering has no axis to follow
  std::vector<double> residuals;  ///< the kept points' distances to the cylinder or surface (for the noise)
  /// The points kept: all of `points` when all_kept, else kept.size().
  std::size_t keptCount(std::size_t points) const { return all_kept ? points : kept.size(); }
};

/// `surface` (the scan's local fits) is needed for kSurface and ignored otherwise. Records the outliers,
/// the threshold, the cylinder (kRobust) or the radius statistics (kPaper) in `report`.
FitStageResult fitModel(const Points3& points, const FitStageConfig& config,
                        const surface::SurfaceNormal* surface, PlanReport& report);

// ---- clean: near-duplicates merged into one target (sparse input) or one target per grid cell (dense) ----

/// \brief How the kept points become targets.
struct CleanStageConfig {
  filters::DuplicateMergeConfig duplicates;  ///< sparse input
  std::size_t dense_points = 200000;         ///< more kept points than this: dense (0: never)
  filters::GridThinningConfig thinning;      ///< dense input
  double stray_curve_fraction = 0.01;        ///< recorded in the report's thinning
  std::size_t min_targets = 4;               ///< fewer distinct targets is a DataError
  /// Whether `kept` points take the dense path.
  bool dense(std::size_t kept) const { return dense_points > 0 && kept > dense_points; }
};

/// \brief The distinct targets.
struct CleanStageResult {
  Points3 candidates;  ///< the targets, not yet ordered
  bool dense = false;  ///< thinned (the dense path) rather than merged
};

/// `kept`, `all_kept` and `residuals` from fitModel. With residuals and no `duplicates.min_radius`, points
/// closer than kNoiseMergeSigmas noise sigmas are merged. \throws DegenerateError when every kept point is at
/// the same place, DataError for fewer than `min_targets` targets.
CleanStageResult cleanTargets(const Points3& points, std::vector<std::size_t> kept, bool all_kept,
                              const std::vector<double>& residuals, const CleanStageConfig& config,
                              PlanReport& report);

// ---- order: the targets in travel order, open or closed ----

/// \brief How the targets are ordered (PlannerConfig::order, closure, max_gap, largest_curve).
struct OrderStageConfig {
  OrderMethod method = OrderMethod::kGeneral;        ///< PlannerConfig::orderMethod()
  curves::Closure closure = curves::Closure::kAuto;  ///< PlannerConfig::closed: auto, yes or no
  double max_closing_gap = 3.0;                      ///< kAngle: see curves::AngleOrderingConfig
  bool largest_curve = false;                        ///< kGeneral: several separate curves: plan the largest
  double max_gap = 0.0;                              ///< kGeneral: see PlannerConfig::max_gap
  std::size_t min_targets = 4;                       ///< kGeneral: the smallest curve
  Axis axis = Axis::z();  ///< kAngle: the angles are about it; kGeneral with has_axis: travel about it
  bool has_axis = true;   ///< FitStageResult::has_axis
  /// The dense path (kGeneral): the largest curve is kept, and a second curve of at least
  /// stray_curve_fraction of its size is a DataError unless largest_curve.
  bool dense = false;
  double stray_curve_fraction = 0.01;  ///< the dense path: a smaller second curve is dropped as strays
};

/// \brief The targets in travel order.
struct OrderStageResult {
  Points3 targets;                ///< in travel order
  std::vector<double> parameter;  ///< kGeneral: each target's arc length along the ordering's backbone
  bool closed = false;            ///< a closed loop (the last target joins the first)
};

/// Order: the candidates in travel order (curves::orderAlongCurve or by angle), recorded in `report`.
OrderStageResult orderTargets(const Points3& candidates, const OrderStageConfig& config, PlanReport& report);

/// The targets' noise per coordinate into report.noise_sigma and noise_source: from the fit's `residuals`
/// (sparse input), else (dense targets are centroids, quieter than the points) along the curve.
void estimateNoise(const OrderStageResult& order, bool dense, const std::vector<double>& residuals,
                   PlanReport& report);

/// Targets off the curve that the ordering threaded onto it (the path would go out to each and come back),
/// standing more than kNoiseMergeSigmas noise sigmas off their neighbours' chord: removed from `order`,
/// listed in report.spikes. Nothing is removed when fewer than 4 targets would be left.
void removeSpikes(OrderStageResult& order, PlanReport& report);

// ---- spline: the path through (or near) the ordered targets, and how adequate the targets are ----

/// \brief The spline's settings (the method's defaults resolved) and the adequacy tolerance.
struct SplineStageConfig {
  curves::PathSplineConfig spline;     ///< parameterization, end condition, smoothing
  double tolerance = 0.0;              ///< adequacy; 0: the larger of 3 noise sigmas and 0.1
  double max_tangent_error_deg = 3.0;  ///< adequacy of the tangent (degrees)
};

/// Section 3.1: the cubic spline through the ordered targets (smoothed for `noise_sigma` when configured);
/// records the spline's settings, its deviation from the targets, the adequacy and the arc length.
curves::PathSplineResult fitSpline(const OrderStageResult& order, double noise_sigma,
                                   const SplineStageConfig& config, PlanReport& report);

// ---- sample and frames: eq. (1)-(5) at points along the spline ----

/// \brief Where the poses are along the spline and how their frames are made.
struct PoseStageConfig {
  curves::SamplingConfig sampling;  ///< subdivisions (the paper's 10), step, chord tolerance
  double max_angle_deg = 0.0;       ///< > 0: consecutive frames turn by at most this (degrees)
  int max_rounds = 24;              ///< of refinement towards max_angle_deg
  poses::TangentMethod tangent = poses::TangentMethod::kAnalytic;  ///< kForwardDifference: eq. (1)-(2)
  bool project_to_surface = false;                                 ///< needs the SurfaceNormal
};

/// \brief The samples and the poses at them.
struct PoseStageResult {
  std::vector<curves::CurveSample> samples;  ///< where the poses are (projected onto the surface if asked)
  poses::PoseEstimationResult frames;        ///< the poses and the largest tangent correction
};

/// Sample: the spline's points, `parts[i]` equal steps in target interval i (of arc length when
/// `arc_steps`, else of the parameter, as the paper's subdivisions).
std::vector<curves::CurveSample> sampleCurve(const curves::CubicSpline3& spline,
                                             const std::vector<int>& parts, bool arc_steps);

/// Frames at `samples` with `normals`; with `project_onto`, each sample is first moved onto that fitted
/// surface and takes the same fit's normal (report.max_projection: the largest move).
poses::PoseEstimationResult estimateFrames(std::vector<curves::CurveSample>& samples, bool closed,
                                           const poses::NormalSource& normals,
                                           const surface::SurfaceNormal* project_onto,
                                           poses::TangentMethod tangent, PlanReport& report);

/// Whether consecutive frames turn by at most `max_angle_deg`; if not, more `parts` where they turn too far.
/// \throws DataError where frames 10^4 parts apart still turn too far (a kink, no sampling helps).
bool refineParts(const std::vector<poses::Pose>& poses, const std::vector<curves::CurveSample>& samples,
                 bool closed, double max_angle_deg, std::vector<int>& parts);

/// Sample, frames, and (with max_angle_deg) refinement rounds of both until consecutive frames turn little
/// enough. `surface` is the projection's fitted surface (project_to_surface), else unused.
PoseStageResult samplePoses(const curves::CubicSpline3& spline, bool closed,
                            const poses::NormalSource& normals, const surface::SurfaceNormal* surface,
                            const PoseStageConfig& config, PlanReport& report);

// ---- report: statistics of the planned poses ----

/// Pose count, tangent correction, chord deviation, smallest radius of curvature, frame rotations between
/// consecutive poses and, when `compare_with_eq3`, the normals' angle to eq. (3)'s z-axis projection.
void reportStatistics(const curves::CubicSpline3& spline, const PoseStageResult& poses, bool closed,
                      bool compare_with_eq3, PlanReport& report);

// ---- tool path, timing, clearance: what the writers export, and whether the tool meets the scene ----

/// The planned poses, closed onto the first pose when `closed` and `loop.close` (poses::closeLoop), with
/// the approach and retract moves (poses::addApproachRetract).
poses::ToolPath buildToolPath(const std::vector<poses::Pose>& planned, bool closed,
                              const poses::LoopClosingConfig& loop,
                              const poses::ApproachRetractConfig& config);

/// The times of `path`'s poses along its arc length, the orientation rate limited (poses::timeAlongPath); the
/// caller puts `t` and `move_speed` in the path.
poses::TimingResult timeToolPath(const poses::ToolPath& path, const poses::TimingConfig& config);

/// The robot's joint path of `path` into report.robot; the path's times stretched where a joint speed binds.
void checkToolPathRobot(poses::ToolPath& path, const robot::RobotCheckConfig& config, int num_threads,
                        PlanReport& report);

/// The tool at every pose of `path` against `scene` (indices are the path's rows) into report.clearance.
void checkToolPathClearance(const poses::ToolPath& path, const clearance::OccupancyOctree& scene,
                            const clearance::ClearanceConfig& config, PlanReport& report);

// ---- each stage's config from the PlannerConfig, as plan() fills them ----

FitStageConfig fitStageConfig(const PlannerConfig& config);      ///< the cylinder fit with num_threads
CleanStageConfig cleanStageConfig(const PlannerConfig& config);  ///< the merge and thinning of PlannerConfig
/// The axis from the fit stage; `dense` from the clean stage.
OrderStageConfig orderStageConfig(const PlannerConfig& config, const FitStageResult& fit, bool dense);
SplineStageConfig splineStageConfig(const PlannerConfig& config);  ///< the method's defaults resolved
PoseStageConfig poseStageConfig(const PlannerConfig& config);      ///< the method's tangent resolved

}  // namespace spacecurve::planner
