#include "spacecurve/planner/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spacecurve/common/coordinate_range.h"
#include "spacecurve/common/error.h"
#include "spacecurve/curves/curve_ordering.h"
#include "spacecurve/curves/curve_sampler.h"
#include "spacecurve/poses/pose_estimation.h"

namespace spacecurve::planner {

Method parseMethod(const std::string& name) {
  if (name == "paper") return Method::kPaper;
  if (name == "robust") return Method::kRobust;
  throw ConfigError("method '" + name + "': expected robust or paper");
}

const char* toString(Method m) { return m == Method::kPaper ? "paper" : "robust"; }

NormalKind parseNormalKind(const std::string& name) {
  if (name == "z-axis") return NormalKind::kZAxis;
  if (name == "cylinder") return NormalKind::kCylinder;
  if (name == "surface") return NormalKind::kSurface;
  throw ConfigError("normal '" + name + "': expected z-axis, cylinder or surface");
}

const char* toString(NormalKind k) {
  return k == NormalKind::kZAxis ? "z-axis" : k == NormalKind::kCylinder ? "cylinder" : "surface";
}

OrderMethod parseOrderMethod(const std::string& name) {
  if (name == "general") return OrderMethod::kGeneral;
  if (name == "angle") return OrderMethod::kAngle;
  throw ConfigError("order '" + name + "': expected general or angle");
}

const char* toString(OrderMethod m) { return m == OrderMethod::kAngle ? "angle" : "general"; }

void PlannerConfig::validate() const {
  sampling.validate();
  if (smoothing < 0.0) throw ConfigError("smoothing must be >= 0 (0: interpolate)");
  if (max_angle_deg < 0.0 || max_angle_deg >= 180.0) throw ConfigError("max angle must be in [0, 180) degrees");
  if (normalKind() == NormalKind::kSurface && !surface) throw ConfigError("--normal: surface needs a scan; expected --surface-cloud scan.pcd with it");
  if (normalKind() == NormalKind::kCylinder && method == Method::kPaper)
    throw ConfigError("--normal: cylinder needs the recovered axis; expected --method robust with it");
  if (project_to_surface && normalKind() != NormalKind::kSurface)
    throw ConfigError("--project-to-surface: no surface to project onto; expected --normal surface (--surface-cloud) with it");
  if (!(outliers.max_sigmas > 0.0)) throw ConfigError("outlier sigmas must be > 0");
  if (duplicates.radius < 0.0) throw ConfigError("merge radius must be >= 0 (0 = automatic)");
  if (!(duplicates.spacing_fraction > 0.0)) throw ConfigError("merge spacing fraction must be > 0");
  if (!(max_closing_gap > 0.0)) throw ConfigError("max closing gap must be > 0");
  if (min_targets < 4) throw ConfigError("min targets must be >= 4");
  cylinder.validate();
  if (scene) clearance.validate();
}

namespace {

Points3 pick(const Points3& points, const std::vector<std::size_t>& indices) {
  Points3 out;
  out.reserve(indices.size());
  for (const std::size_t i : indices) out.push_back(points[i]);
  return out;
}

}  // namespace

PlanResult plan(const io::PointSet& input, const PlannerConfig& config) {
  config.validate();
  checkCoordinateRange(input.points);
  if (config.surface) checkCoordinateRange(*config.surface);
  PlanResult result;
  PlanReport& report = result.report;
  report.input = input.source;
  report.method = config.method;
  report.points_read = input.points.size();
  report.groups = input.group_count;
  report.nan_dropped = input.nan_dropped;

  // Gross outliers. kPaper: radius about z far from the median radius (the paper's cylinder stands on z).
  // kRobust: off the recovered cylinder's surface.
  std::vector<std::size_t> kept;
  Axis axis = Axis::z();
  const bool has_axis = config.normalKind() != NormalKind::kSurface;
  constexpr std::size_t kStages = 5;  // for the progress hook: outliers, duplicates, order, spline, poses
  config.progress(config.method == Method::kRobust && has_axis ? "fitting the cylinder" : "removing outliers", 0, kStages);
  if (config.method == Method::kPaper) {
    const filters::RadialOutlierResult radial = filters::findRadialOutliers(input.points, config.outliers);
    report.outlier_rule = config.outliers;
    report.median_radius = radial.median_radius;
    report.radius_sigma = radial.sigma;
    report.outlier_threshold = radial.threshold;
    for (const std::size_t i : radial.outliers)
      report.outliers.push_back({i, input.points[i], radial.radius[i] - radial.median_radius,
                                 std::abs(radial.radius[i] - radial.median_radius) / radial.sigma});
    kept = radial.inliers;
    axis = config.outliers.axis;
  } else if (config.normalKind() == NormalKind::kSurface) {
    // Any surface: no axis to recover; the targets are kept as measured (duplicates still merge).
    kept.resize(input.points.size());
    for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  } else {
    const fitting::CylinderFitResult fit = fitting::fitCylinder(input.points, nullptr, config.cylinder);
    report.cylinder = fit.model;
    report.cylinder_hypotheses = fit.hypotheses;
    report.outlier_threshold = fit.model.threshold;
    const double sigma = fit.model.threshold / 5.0;  // the automatic threshold is 5 robust sigmas
    std::vector<bool> inlier(input.points.size(), false);
    for (const std::size_t i : fit.inliers) inlier[i] = true;
    for (std::size_t i = 0; i < input.points.size(); ++i) {
      if (inlier[i]) continue;
      const double d = fit.model.signedDistance(input.points[i]);
      report.outliers.push_back({i, input.points[i], d, std::abs(d) / sigma});
    }
    kept = fit.inliers;
    axis = fit.model.axis;
  }

  // Points that all coincide define no curve (and give the automatic merge radius 0, so none would merge).
  if (!kept.empty()) {
    const Eigen::Vector3d& first = input.points[kept.front()];
    if (std::all_of(kept.begin(), kept.end(), [&](std::size_t i) { return input.points[i] == first; }))
      throw DegenerateError("all " + std::to_string(kept.size()) +
                            " points are at the same place, they define no curve; expected points spread along a curve");
  }

  // Near-duplicates where views overlap become one target.
  config.progress("merging duplicates", 1, kStages);
  const filters::DuplicateMergeResult merged =
      filters::mergeDuplicates(pick(input.points, kept), config.duplicates);
  report.merge_radius = merged.radius;
  report.merge_radius_automatic = merged.radius_automatic;
  report.target_spacing = merged.spacing;
  report.duplicates_merged = merged.merged;
  for (const auto& cluster : merged.clusters) {
    if (cluster.size() < 2) continue;
    std::vector<std::size_t> members;
    for (const std::size_t k : cluster) members.push_back(kept[k]);
    report.merged_groups.push_back(members);
  }
  report.targets = merged.points.size();
  if (merged.points.size() < config.min_targets)
    throw DataError("fewer than " + std::to_string(config.min_targets) + " distinct targets after cleaning (" +
                    std::to_string(merged.points.size()) + " of " + std::to_string(input.points.size()) +
                    " points left: " + std::to_string(report.outliers.size()) + " outliers, " +
                    std::to_string(merged.merged) + " duplicates); expected at least " +
                    std::to_string(config.min_targets) + " distinct targets");

  // Order: the paper by angle about z; kRobust along the curve (helices, seams), travel counter-clockwise
  // about the recovered axis.
  report.order = config.orderMethod();
  config.progress("ordering the targets", 2, kStages);
  std::vector<double> parameter;
  Points3 targets;
  if (report.order == OrderMethod::kAngle) {
    curves::AngleOrderingConfig ordering;
    ordering.axis = axis;
    ordering.closure = config.closure;
    ordering.max_closing_gap = config.max_closing_gap;
    const curves::CurveOrder order = curves::orderByAngle(merged.points, ordering);
    report.closed = order.closed;
    report.largest_gap = order.largest_gap;
    report.median_step = order.median_step;
    targets = pick(merged.points, order.order);
  } else {
    curves::CurveOrderingConfig ordering;
    ordering.closure = config.closure;
    ordering.keep_largest = config.largest_curve;
    if (has_axis) ordering.axis = axis;
    const curves::CurveOrderingResult order = curves::orderAlongCurve(merged.points, ordering);
    report.closed = order.order.closed;
    report.largest_gap = order.order.largest_gap;
    report.median_step = order.order.median_step;
    report.curve_sizes = order.curve_sizes;
    report.curve_dropped = order.dropped;
    targets = pick(merged.points, order.order.order);
    parameter = order.parameter;
    if (targets.size() < config.min_targets)
      throw DataError("the largest curve has " + std::to_string(targets.size()) + " targets; expected at least " +
                      std::to_string(config.min_targets));
  }
  result.targets = targets;

  // Section 3.1: cubic spline through the ordered targets (or a smoothing spline near dense samples).
  report.parameterization = config.parameterization;
  report.smoothing = config.smoothing;
  config.progress("fitting the spline", 3, kStages);
  curves::CubicSpline3 spline;
  if (config.smoothing > 0.0) {
    spline = fitting::smoothingSpline(targets, config.smoothing, parameter.empty() ? nullptr : &parameter, report.closed);
  } else {
    fitting::SplineFittingConfig spline_config;
    spline_config.parameterization = config.parameterization;
    spline_config.closed = report.closed;
    spline = fitting::interpolateSpline(targets, spline_config);
  }
  report.arc_length = spline.length();

  // Sampling, tangents, normals, frames: eq. (1)-(5). kRobust departs from eq. (3) (b is radial from the
  // recovered axis) and from eq. (1)-(2) (k is the spline's derivative).
  const char* pose_stage = config.normalKind() == NormalKind::kSurface ? "surface normals and poses" : "estimating poses";
  config.progress(pose_stage, 4, kStages);
  const poses::ZAxisNormal z_normals;
  const poses::CylinderNormal axis_normals(axis);
  std::unique_ptr<poses::SurfaceNormal> surface_normals;
  if (config.normalKind() == NormalKind::kSurface) {
    surface_normals = std::make_unique<poses::SurfaceNormal>(*config.surface, config.surface_normals);
    report.surface_points = config.surface->size();
  }
  const poses::NormalSource& normals =
      config.normalKind() == NormalKind::kZAxis      ? static_cast<const poses::NormalSource&>(z_normals)
      : config.normalKind() == NormalKind::kCylinder ? static_cast<const poses::NormalSource&>(axis_normals)
                                                     : static_cast<const poses::NormalSource&>(*surface_normals);
  const poses::TangentMethod tangent = config.tangentMethod();
  report.sampling = config.sampling;
  report.max_angle_deg = config.max_angle_deg;
  std::vector<int> parts = curves::partsPerSegment(spline, config.sampling);
  const bool arc_steps = !config.sampling.paperSteps() || config.max_angle_deg > 0.0;
  std::vector<curves::CurveSample> samples;
  poses::PoseEstimationResult estimated;
  for (int round = 0; round < 24; ++round) {  // refine where consecutive frames turn too far
    samples = curves::sampleParts(spline, parts, arc_steps);
    if (config.project_to_surface) {  // onto the fitted surface, with the normals of the same fits
      Points3 positions, b;
      for (const auto& sample : samples) positions.push_back(sample.p);
      const auto estimates = surface_normals->estimate(positions);
      report.max_projection = 0.0;
      for (std::size_t j = 0; j < samples.size(); ++j) {
        report.max_projection = std::max(report.max_projection, (estimates[j].projected - samples[j].p).norm());
        samples[j].p = estimates[j].projected;
        b.push_back(estimates[j].normal);
      }
      estimated = poses::estimatePoses(samples, report.closed, b, tangent);
    } else {
      estimated = poses::estimatePoses(samples, report.closed, normals, tangent);
    }
    if (!(config.max_angle_deg > 0.0)) break;
    const double limit = config.max_angle_deg * M_PI / 180.0;
    std::vector<double> worst(parts.size(), 0.0);  // largest turn / limit in each segment this round
    const std::size_t count = estimated.poses.size();
    for (std::size_t j = 0; j + 1 < count + (report.closed ? 1 : 0); ++j) {
      const double angle = poses::rotationBetween(estimated.poses[j], estimated.poses[(j + 1) % count]);
      const std::size_t segment = std::min(samples[j].segment, parts.size() - 1);
      worst[segment] = std::max(worst[segment], angle / limit);
    }
    bool ok = true;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (worst[i] <= 1.0) continue;
      ok = false;
      // A frame that still turns too far between 10^4 parts of one interval turns at a kink, where no
      // amount of sampling helps (found by fuzz_planner: 24 rounds of 10^6 parts took minutes).
      if (parts[i] >= 10000)
        throw DataError("consecutive frames in target interval " + std::to_string(i) + " turn by " +
                        std::to_string(worst[i] * config.max_angle_deg) + " degrees even " + std::to_string(parts[i]) +
                        " parts apart (a kink); expected --smoothing or a larger --max-angle");
      const int wanted = static_cast<int>(std::min(std::ceil(parts[i] * std::max(1.2, 1.05 * worst[i])), 1e6));
      parts[i] = std::min(std::max(parts[i] + 1, wanted), 1000000);
    }
    if (ok) break;
    curves::checkPoseCount(parts);
  }
  report.normal = normals.name();
  report.surface_ignored = config.surface && config.normalKind() != NormalKind::kSurface;
  report.tangent = poses::toString(tangent);
  report.poses = estimated.poses.size();
  report.max_tangent_correction_deg = estimated.max_tangent_correction_deg;
  report.max_chord_deviation = curves::largestChordDeviation(spline, samples);
  double kappa = 0.0;
  for (std::size_t i = 0; i < spline.segmentCount(); ++i)
    for (int k = 0; k <= 16; ++k) kappa = std::max(kappa, spline.curvature(i, k / 16.0));
  report.min_radius_of_curvature = kappa > 0.0 ? 1.0 / kappa : std::numeric_limits<double>::infinity();
  std::vector<double> rotations;
  const std::size_t count = estimated.poses.size();
  for (std::size_t j = 0; j + 1 < count + (report.closed && count > 1 ? 1 : 0); ++j)
    rotations.push_back(poses::rotationBetween(estimated.poses[j], estimated.poses[(j + 1) % count]) * 180.0 / M_PI);
  if (!rotations.empty()) {
    report.max_frame_rotation_deg = *std::max_element(rotations.begin(), rotations.end());
    std::nth_element(rotations.begin(), rotations.begin() + static_cast<std::ptrdiff_t>(rotations.size() / 2),
                     rotations.end());
    report.median_frame_rotation_deg = rotations[rotations.size() / 2];
  }
  if (config.method == Method::kRobust && config.normalKind() == NormalKind::kCylinder) {
    std::vector<double> differences;
    for (const auto& pose : estimated.poses)
      differences.push_back(std::acos(std::clamp(pose.b().dot(z_normals.normalAt(pose.position())), -1.0, 1.0)) *
                            180.0 / M_PI);
    if (!differences.empty()) {
      report.max_normal_difference_deg = *std::max_element(differences.begin(), differences.end());
      std::nth_element(differences.begin(), differences.begin() + static_cast<std::ptrdiff_t>(differences.size() / 2),
                       differences.end());
      report.median_normal_difference_deg = differences[differences.size() / 2];
    }
  }
  result.poses = std::move(estimated.poses);
  if (config.scene) {  // the optional clearance stage, on the poses as written
    report.clearance = poses::checkClearance(result.poses, *config.scene, config.clearance);
    report.scene = config.scene->source();
    report.scene_points = config.scene->sourcePoints();
  }
  config.progress(pose_stage, kStages, kStages);
  return result;
}

}  // namespace spacecurve::planner
