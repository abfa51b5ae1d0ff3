#include "spacecurve/planner/planner.h"

#include <algorithm>
#include <cmath>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/curve_sampler.h"
#include "spacecurve/poses/pose_estimation.h"

namespace spacecurve::planner {

Method parseMethod(const std::string& name) {
  if (name == "paper") return Method::kPaper;
  if (name == "robust") return Method::kRobust;
  throw ConfigError("method '" + name + "': expected robust or paper");
}

const char* toString(Method m) { return m == Method::kPaper ? "paper" : "robust"; }

void PlannerConfig::validate() const {
  if (subdivisions < 1 || subdivisions > 100000)
    throw ConfigError("subdivisions must be in [1, 100000], got " + std::to_string(subdivisions));
  if (!(outliers.max_sigmas > 0.0)) throw ConfigError("outlier sigmas must be > 0");
  if (duplicates.radius < 0.0) throw ConfigError("merge radius must be >= 0 (0 = automatic)");
  if (!(duplicates.spacing_fraction > 0.0)) throw ConfigError("merge spacing fraction must be > 0");
  if (!(max_closing_gap > 0.0)) throw ConfigError("max closing gap must be > 0");
  if (min_targets < 4) throw ConfigError("min targets must be >= 4");
  cylinder.validate();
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

  // Near-duplicates where views overlap become one target.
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
                    std::to_string(merged.merged) + " duplicates)");

  // The paper orders its targets by angle about the z axis; kRobust about the recovered axis.
  curves::AngleOrderingConfig ordering;
  ordering.axis = axis;
  ordering.closure = config.closure;
  ordering.max_closing_gap = config.max_closing_gap;
  const curves::CurveOrder order = curves::orderByAngle(merged.points, ordering);
  report.closed = order.closed;
  report.largest_gap = order.largest_gap;
  report.median_step = order.median_step;
  result.targets = pick(merged.points, order.order);

  // Section 3.1: cubic spline through the ordered targets, then equal parameter steps.
  fitting::SplineFittingConfig spline_config;
  spline_config.parameterization = config.parameterization;
  spline_config.closed = order.closed;
  const curves::CubicSpline3 spline = fitting::interpolateSpline(result.targets, spline_config);
  report.parameterization = config.parameterization;
  report.subdivisions = config.subdivisions;
  report.arc_length = spline.length();
  const auto samples = curves::sampleSubdivisions(spline, config.subdivisions);

  // eq. (1)-(5); kRobust departs from eq. (3): b is radial from the recovered axis, not from z.
  const poses::ZAxisNormal z_normals;
  const poses::AxisNormal axis_normals(axis);
  const poses::NormalSource& normals =
      config.method == Method::kPaper ? static_cast<const poses::NormalSource&>(z_normals) : axis_normals;
  poses::PoseEstimationResult estimated = poses::estimatePosesByDifference(samples, order.closed, normals);
  report.normal = normals.name();
  if (config.method == Method::kRobust) {
    std::vector<double> differences;
    for (const auto& pose : estimated.poses)
      differences.push_back(std::acos(std::clamp(pose.b().dot(z_normals.normalAt(pose.position())), -1.0, 1.0)) *
                            180.0 / M_PI);
    if (!differences.empty()) {
      report.max_normal_difference_deg = *std::max_element(differences.begin(), differences.end());
      std::nth_element(differences.begin(), differences.begin() + differences.size() / 2, differences.end());
      report.median_normal_difference_deg = differences[differences.size() / 2];
    }
  }
  report.poses = estimated.poses.size();
  report.max_tangent_correction_deg = estimated.max_tangent_correction_deg;
  result.poses = std::move(estimated.poses);
  return result;
}

}  // namespace spacecurve::planner
