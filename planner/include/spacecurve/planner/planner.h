#pragma once
/// \file planner.h
/// \brief The whole pipeline, from read points to poses, composed from the stages' own functions.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spacecurve/clearance/clearance_check.h"
#include "spacecurve/common/progress.h"
#include "spacecurve/common/types.h"
#include "spacecurve/curves/angle_ordering.h"
#include "spacecurve/curves/curve_ordering.h"
#include "spacecurve/curves/curve_sampler.h"
#include "spacecurve/curves/path_spline.h"
#include "spacecurve/curves/sampling_adequacy.h"
#include "spacecurve/curves/spline_fitting.h"
#include "spacecurve/filters/grid_thinning.h"
#include "spacecurve/filters/merge_duplicates.h"
#include "spacecurve/filters/radial_outlier_rule.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/io/point_set.h"
#include "spacecurve/poses/approach_retract.h"
#include "spacecurve/poses/loop_closing.h"
#include "spacecurve/poses/pose.h"
#include "spacecurve/poses/pose_estimation.h"
#include "spacecurve/poses/sharp_turns.h"
#include "spacecurve/poses/timing.h"
#include "spacecurve/poses/tool_path.h"
#include "spacecurve/robot/robot_check.h"
#include "spacecurve/surface/surface_normal.h"

namespace spacecurve::planner {

/// The method. `kRobust` (default) recovers the cylinder's axis; `kPaper` assumes it is the z axis.
enum class Method { kRobust, kPaper };
Method parseMethod(const std::string& name);  ///< `robust` or `paper`; ConfigError otherwise
const char* toString(Method m);               ///< `robust` or `paper`

/// Where the pose normal `b` comes from: eq. (3) (z axis), the recovered cylinder, or a surface scan.
enum class NormalKind { kZAxis, kCylinder, kSurface };
NormalKind parseNormalKind(const std::string& name);  ///< `z-axis`, `cylinder` or `surface`
const char* toString(NormalKind k);                   ///< `z-axis`, `cylinder` or `surface`

/// How targets are ordered: along the curve (curves::orderAlongCurve) or by angle about the axis.
enum class OrderMethod { kGeneral, kAngle };
OrderMethod parseOrderMethod(const std::string& name);  ///< `general` or `angle`
const char* toString(OrderMethod m);                    ///< `general` or `angle`

/// \brief Every option of a plan, with the paper's values as defaults.
/// \details The members follow the stages of plan() (plan_stages.h): fit (method, cylinder, outliers), clean
/// (duplicates, dense_points, thinning), order, spline, sample and frames, tool path (approach_retract),
/// timing, clearance (scene); `num_threads` is the one thread count of every stage.
/// \code
///   spacecurve::planner::PlannerConfig config;        // robust method, 10 subdivisions
///   config.sampling.step = 2.0;                       // no two poses farther apart than 2 mm
///   config.smoothing = 0.0;                           // interpolate the targets exactly
///   config.approach_retract = {20.0, 20.0};           // come in and leave 20 mm along b
///   config.timing = spacecurve::poses::TimingConfig{50.0, 0.0};  // 50 mm/s: result.path.t
///   config.validate();                                // ConfigError for a value out of range
///   auto result = spacecurve::planner::plan(input, config);
/// \endcode
struct PlannerConfig {
  Method method = Method::kRobust;      ///< the method: the defaults of the optional members below follow it
  fitting::CylinderFitConfig cylinder;  ///< kRobust: the axis recovery; its inliers are the targets
  filters::RadialOutlierConfig outliers;     ///< kPaper: radial outlier rule about z
  filters::DuplicateMergeConfig duplicates;  ///< the sparse path's duplicate merging
  /// Dense input: with more points kept after the outlier stage than this, the kept points are thinned to
  /// one target per grid cell (filters::gridThin) instead of merged, and separate curves much smaller than
  /// the largest are dropped as strays. 0: never thin.
  std::size_t dense_points = 200000;
  filters::GridThinningConfig thinning;  ///< the dense path's grid (default: at most 50,000 cells)
  /// Dense path: a separate curve with fewer targets than this fraction of the largest curve's is a
  /// cluster of stray points and is dropped; a larger one is an error unless `largest_curve`.
  double stray_curve_fraction = 0.01;
  curves::Closure closure = curves::Closure::kAuto;  ///< closed or open curve; kAuto: from the evidence
  double max_closing_gap = 3.0;                      ///< angle ordering: see curves::AngleOrderingConfig
  std::optional<OrderMethod> order;                  ///< default: kAngle for kPaper, kGeneral for kRobust
  bool largest_curve = false;                        ///< several separate curves: plan the largest
  /// General ordering: > 0, a gap longer than this separates curves and no shorter one does (input
  /// units); 0: from the evidence (curves::CurveOrderingConfig::max_gap).
  double max_gap = 0.0;
  /// Empty: the method's (kRobust: chord length, which follows the curve's arc length where targets are
  /// unevenly spaced; kPaper: centripetal, as the paper's cscvn).
  std::optional<curves::Parameterization> parameterization;
  /// curves::kAutoSmoothing: for the targets' estimated noise; 0: interpolate exactly; E > 0: a smoothing
  /// spline within E of every target. Empty: the method's (kRobust: automatic; kPaper: 0, the paper's).
  std::optional<double> smoothing;
  /// Open curves. Empty: the method's (kRobust: not-a-knot; kPaper: natural, as the paper's cscvn).
  std::optional<curves::EndCondition> end_condition;
  /// A segment whose estimated distance from the real curve exceeds this is reported (input units);
  /// 0: the larger of 3 noise sigmas and 0.1.
  double tolerance = 0.0;
  /// A segment whose tangent the targets' noise and the smoothing's cut may turn farther than this from
  /// the real curve's is reported (degrees, > 0 and < 90).
  double max_tangent_error_deg = 3.0;
  curves::SamplingConfig sampling;              ///< subdivisions (the paper's 10), step, chord tolerance
  double max_angle_deg = 0.0;                   ///< > 0: consecutive frames turn by at most this (degrees)
  std::optional<poses::TangentMethod> tangent;  ///< default: forward difference for kPaper, analytic else
  /// Default: kZAxis for kPaper, kCylinder for kRobust; kSurface when a surface scan is given.
  std::optional<NormalKind> normal;
  std::shared_ptr<const Points3> surface;        ///< the workpiece's dense scan, for kSurface
  surface::SurfaceNormalConfig surface_normals;  ///< including the viewpoint (out of the material)
  bool project_to_surface = false;               ///< kSurface: move each pose onto the fitted surface
  std::size_t min_targets = 4;                   ///< fewer distinct targets after cleaning is an error
  /// The plan-quality guard (poses::findSharpTurns, the median target step as the bends' yardstick): a
  /// plan with a sharp turn is a poses::SharpTurnError unless `allow_sharp_turns` (then only reported).
  poses::SharpTurnConfig sharp_turns;
  bool allow_sharp_turns =
      false;  ///< plan a path with sharp turns anyway (listed in PlanReport::sharp_turns)
  /// Optional last stage: the tool's clearance at every pose of the tool path (PlanResult::path) against
  /// this occupancy octree of the scene.
  std::shared_ptr<const clearance::OccupancyOctree> scene;
  clearance::ClearanceConfig clearance;  ///< the tool; its num_threads is overridden by num_threads
  /// Tool path: a pose this far along b before the first planned pose and after the last (0: none).
  poses::ApproachRetractConfig approach_retract;
  /// Tool path of a closed curve: back onto the first pose and `overlap` past it (poses::closeLoop; the
  /// command line closes robot programs). Ignored for an open curve (PlanReport::loop_closed says which).
  poses::LoopClosingConfig loop_closing;
  /// Timing: a time for every pose of the tool path at this speed (and ramp); empty: the path is not timed.
  std::optional<poses::TimingConfig> timing;
  /// A rotationally symmetric tool: the tool path's frames turn least about b (poses::withFreeToolAxis), so
  /// that its `k` is no longer the tangent: for robot programs only. The report's timing then also gives
  /// the paper frame's fastest turn (PlanReport::fixed_axis_max_orientation_rate).
  bool free_tool_axis = false;
  /// Optional stage after the timing: the tool path placed in front of this robot, its joint path (every
  /// pose's inverse kinematics and a search for one configuration, robot/joint_path.h), the times stretched
  /// where a joint speed binds. Its search's num_threads is overridden by num_threads.
  std::optional<robot::RobotCheckConfig> robot;
  /// OpenMP threads of every stage (cylinder fit, surface normals, ordering, sampling, clearance); 0:
  /// OpenMP's default. It overrides the num_threads of the stage configs above. Results do not depend on it.
  int num_threads = 0;
  ProgressHook progress;  ///< called at each stage (stage, stages done, stages); may be empty

  /// The normal source in force: `normal`, else kSurface with a scan, else the method's.
  NormalKind normalKind() const {
    if (normal) return *normal;
    if (surface) return NormalKind::kSurface;
    return method == Method::kPaper ? NormalKind::kZAxis : NormalKind::kCylinder;
  }
  /// The ordering in force: `order`, else the method's.
  OrderMethod orderMethod() const {
    return order.value_or(method == Method::kPaper ? OrderMethod::kAngle : OrderMethod::kGeneral);
  }
  /// The parameterization in force: `parameterization`, else the method's.
  curves::Parameterization parameterizationKind() const {
    return parameterization.value_or(method == Method::kPaper ? curves::Parameterization::kCentripetal
                                                              : curves::Parameterization::kChordLength);
  }
  /// The smoothing in force: `smoothing`, else the method's.
  double smoothingValue() const {
    return smoothing.value_or(method == Method::kPaper ? 0.0 : curves::kAutoSmoothing);
  }
  /// The end condition in force: `end_condition`, else the method's.
  curves::EndCondition endCondition() const {
    return end_condition.value_or(method == Method::kPaper ? curves::EndCondition::kNatural
                                                           : curves::EndCondition::kNotAKnot);
  }
  /// The tangent in force: `tangent`, else the method's.
  poses::TangentMethod tangentMethod() const {
    return tangent.value_or(method == Method::kPaper ? poses::TangentMethod::kForwardDifference
                                                     : poses::TangentMethod::kAnalytic);
  }

  /// \throws ConfigError for a value out of range.
  void validate() const;
};

/// \brief One removed outlier, for the report.
struct RemovedOutlier {
  std::size_t index;      ///< in the input
  Eigen::Vector3d point;  ///< its coordinates
  double deviation;  ///< kPaper: radius about z minus the median; kRobust: signed distance to the surface
  double sigmas;     ///< |deviation| / robust sigma
};

/// The report lists at most this many removed outliers (the first by input index); it counts them all.
inline constexpr std::size_t kMaxListedOutliers = 10000;

/// \brief The dense path's thinning (PlannerConfig::dense_points), from filters::GridThinningResult.
struct ThinningReport {
  std::size_t points = 0;             ///< kept points thinned
  double cell = 0.0;                  ///< grid cell edge
  bool cell_automatic = false;        ///< the cell chosen by the automatic rule (not configured)
  std::size_t max_cells = 0;          ///< the automatic cell's limit
  double min_cell_sigmas = 0.0;       ///< the automatic cell's floor, in cross-section sigmas
  double cross_sigma = 0.0;           ///< the kept points' measured spread across the curve
  std::size_t cells = 0;              ///< occupied cells
  std::size_t median_count = 0;       ///< points in the median occupied cell
  double min_fraction = 0.0;          ///< of the median cell's points: min_count
  std::size_t min_count = 0;          ///< fewer points than this: a cell of strays, dropped
  std::size_t dropped_cells = 0;      ///< cells of strays dropped
  std::size_t dropped_points = 0;     ///< the points in them
  double stray_curve_fraction = 0.0;  ///< PlannerConfig::stray_curve_fraction in force
};

/// \brief The fit stage's outliers: the report's `outliers` object.
struct OutliersReport {
  filters::RadialOutlierConfig radial;  ///< kPaper: the rule (`axis_point`, `axis_direction`, `max_sigmas`)
  double median_radius = 0.0;           ///< kPaper
  double sigma = 0.0;                   ///< kPaper: the radii's robust sigma
  double threshold = 0.0;               ///< largest deviation kept
  std::size_t removed = 0;              ///< outliers removed (all, listed or not)
  std::vector<RemovedOutlier> points;   ///< the first kMaxListedOutliers of them, by input index
};

/// \brief The clean stage's merging (the sparse path): the report's `duplicates` object.
struct DuplicatesReport {
  double radius = 0.0;            ///< points closer than this are one target
  bool radius_automatic = false;  ///< the radius chosen from the target spacing (not configured)
  double target_spacing = 0.0;    ///< the targets' typical spacing the automatic radius is scaled from
  std::size_t merged = 0;         ///< points merged into others (the dense path: into their cell's target)
  std::vector<std::vector<std::size_t>> groups;  ///< input indices merged into one target
};

/// \brief The targets' noise per coordinate, estimated: the report's `noise` object.
struct NoiseReport {
  double sigma = 0.0;  ///< the estimated standard deviation per coordinate (input units)
  std::string source;  ///< "cylinder", "surface" or "along the curve"
};

/// \brief The spline stage's adequacy estimate: the report's `adequacy` object.
struct AdequacyReport {
  double tolerance = 0.0;              ///< PlannerConfig::tolerance in force (input units)
  std::size_t flagged = 0;             ///< estimates above the tolerance
  double max_tangent_error_deg = 0.0;  ///< PlannerConfig::max_tangent_error_deg in force
  std::size_t tangent_flagged = 0;     ///< tangent estimates above it
  /// How the tangent was estimated (the factors in force), or why it was not (then every tangent_deg is 0).
  std::string tangent_method;
  bool tangent_estimated = false;  ///< false: sigma 0, a smoothing distance E, or over 4000 targets
  std::vector<curves::SegmentAdequacy> segments;  ///< one per target interval
};

/// \brief What each stage did. The objects of the JSON report (reportToJson) are members of the same name
/// (`cylinder`, `outliers`, `thinning`, `duplicates`, `closure`, `noise`, `adequacy`, `clearance`); its
/// top-level values are the scalars here, most of the same name.
struct PlanReport {
  std::string input;                               ///< the input's source (its path, or what the caller set)
  Method method = Method::kPaper;                  ///< the method that ran
  std::size_t points_read = 0;                     ///< points read
  std::size_t groups = 1;                          ///< point groups of the file (repeated x,y,z columns)
  std::size_t nan_dropped = 0;                     ///< non-finite points dropped by the reader
  std::optional<fitting::CylinderModel> cylinder;  ///< kRobust: the recovered cylinder
  std::size_t cylinder_hypotheses = 0;             ///< kRobust: candidate cylinders scored
  /// kRobust: no cylinder within the targets' extent fitted and the radius found is past it
  /// (fitting::CylinderFitResult::wide_radius): a short arc, whose targets on one curve may lie on other
  /// cylinders too; the plan warns.
  bool cylinder_wide_radius = false;
  /// kRobust: the largest angle between a pose's normal and eq. (3)'s z-axis projection at the same point.
  double max_normal_difference_deg = 0.0;
  double median_normal_difference_deg = 0.0;  ///< the median of the same angles
  OutliersReport outliers;                    ///< the fit stage's outliers
  std::optional<ThinningReport>
      thinning;                 ///< the dense path: set instead of the duplicates' radius and groups
  DuplicatesReport duplicates;  ///< the sparse path; `merged` on both
  std::size_t targets = 0;      ///< targets planned
  bool closed = false;          ///< the curve is closed
  bool loop_closed = false;     ///< the tool path returns onto its first pose (PlannerConfig::loop_closing)
  double largest_gap = 0.0;     ///< the widest step between consecutive targets
  double median_step = 0.0;     ///< the median step between consecutive targets
  OrderMethod order = OrderMethod::kAngle;  ///< the ordering that ran
  std::vector<std::size_t> curve_sizes;     ///< general ordering: points of each separate curve found
  std::size_t curve_dropped = 0;    ///< targets left out with largest_curve, or as stray curves (dense path)
  Points3 spikes;                   ///< general ordering: targets off the curve, removed after ordering
  std::size_t stray_targets = 0;    ///< general ordering: targets of pieces too small to be curves, dropped
  double max_gap = 0.0;             ///< general ordering: the configured override (0: the evidence)
  std::vector<curves::Gap> breaks;  ///< general ordering: the gaps that separated curves
  std::vector<curves::Gap> largest_gaps;  ///< general ordering: the planned curve's largest gaps
  curves::ClosureEvidence closure;        ///< general ordering: why open or closed
  NoiseReport noise;                      ///< the targets' estimated noise
  curves::Parameterization parameterization = curves::Parameterization::kCentripetal;  ///< in force
  double smoothing = 0.0;             ///< as configured (curves::kAutoSmoothing: automatic)
  double smoothing_lambda = 0.0;      ///< the weight the automatic smoothing chose (0: none)
  double max_target_deviation = 0.0;  ///< largest distance of the path from a target
  curves::EndCondition end_condition = curves::EndCondition::kNatural;  ///< in force (open curves)
  AdequacyReport adequacy;                                              ///< where a target is missing
  curves::SamplingConfig sampling;                                      ///< the sampling rules in force
  double max_angle_deg = 0.0;              ///< the frame-angle rule in force (0: off)
  std::size_t poses = 0;                   ///< poses planned
  double arc_length = 0.0;                 ///< the spline's length
  double max_chord_deviation = 0.0;        ///< between the spline and the chord of consecutive poses
  double min_radius_of_curvature = 0.0;    ///< of the spline (infinite for a straight one)
  double max_frame_rotation_deg = 0.0;     ///< the largest rotation between consecutive poses
  double median_frame_rotation_deg = 0.0;  ///< the median rotation between consecutive poses
  poses::SharpTurnResult sharp_turns;  ///< the guard's findings (only with allow_sharp_turns: else an error)
  std::string tangent = "forward-difference";  ///< the tangent method that ran
  std::string normal = "z-axis";               ///< the normal source that ran
  std::size_t surface_points = 0;              ///< kSurface: points of the scan
  bool surface_ignored = false;                ///< a scan was given but another normal source was chosen
  double max_projection = 0.0;                 ///< kSurface with project_to_surface: the largest move
  double max_tangent_correction_deg = 0.0;     ///< the largest correction making k perpendicular to b
  /// With a timing: the profile, the orientation rate before and after its limit, the slowed stretches. Its
  /// `t` and `move_speed` are moved into PlanResult::path (empty here).
  std::optional<poses::TimingResult> timing;
  /// With a timing and free_tool_axis: the fastest the paper's frame would turn at the speed profile, rad/s
  /// (timing->max_orientation_rate is the free axis's).
  std::optional<double> fixed_axis_max_orientation_rate;
  /// With a robot: the joint path (one row per tool-path pose), reach and joint speeds.
  std::optional<robot::RobotCheckResult> robot;
  std::optional<clearance::ClearanceResult> clearance;  ///< with a scene: colliding poses and their clearance
  std::string scene;                                    ///< the scene's source
  std::size_t scene_points = 0;  ///< points the scene's octree was built from (0: a file)
};

/// \brief The poses, the ordered targets they pass through, the tool path to export, and the report.
struct PlanResult {
  std::vector<poses::Pose> poses;  ///< the planned poses along the curve
  Points3 targets;                 ///< the cleaned targets in travel order (pose rows with u = 0 sit on them)
  /// What writers::writePoses exports: the poses with the approach and retract moves and, with a timing,
  /// times. The clearance stage checks these poses (its indices are this path's rows).
  poses::ToolPath path;
  PlanReport report;  ///< what each stage did
};

/// \brief Runs the pipeline of docs/design.md on `input`: the stages of plan_stages.h, one call each.
/// \details `spacecurve plan IN -o path.src --speed 50 --approach 20 --retract 20 --scene scene.xyz` is, with
/// the library alone (tests/planner/test_library_plan.cpp checks that the bytes are the CLI's):
/// \code
///   auto input = spacecurve::io::readPoints("samples/seed_table1.tsv");
///   spacecurve::planner::PlannerConfig config;
///   config.approach_retract = {20.0, 20.0};
///   config.timing = spacecurve::poses::TimingConfig{50.0, 0.0};
///   config.scene = std::make_shared<const spacecurve::clearance::OccupancyOctree>(
///       spacecurve::clearance::readScene("scene.xyz", 1.0));  // io/octree_file.h; 1.0: the octree's cell
///       edge
///   auto result = spacecurve::planner::plan(input, config);  // result.report.clearance: colliding poses
///   auto out = spacecurve::writers::ExportConfig::forFormat(spacecurve::writers::PoseFormat::kKrl);
///   out.speed = 50.0;                                        // the program's $VEL (writers/pose_writer.h)
///   out.max_orientation_rate = config.timing->max_orientation_rate;  // its $VEL.ORI1/2
///   out.program_name = spacecurve::writers::programNameFromPath("path.src");
///   spacecurve::writers::writePoses("path.src", result.path, out);
/// \endcode
/// \throws ConfigError for a bad config, DataError when the points cannot be planned.
PlanResult plan(const io::PointSet& input, const PlannerConfig& config = {});

/// The report as a JSON document (pretty-printed, keys in a fixed order).
std::string reportToJson(const PlanReport& report);

}  // namespace spacecurve::planner
