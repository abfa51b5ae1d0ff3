// The fit stage of plan(): the model the points lie on (the radial rule about z, the recovered cylinder or
// the scanned surface) and the points off it.
#include <cmath>
#include <limits>
#include <numeric>

#include "spacecurve/common/error.h"
#include "spacecurve/fitting/noise_estimate.h"
#include "spacecurve/planner/plan_stages.h"

namespace spacecurve::planner {
namespace {

// Counted always, listed up to kMaxListedOutliers (a dense scan's millions would make the report unusable).
void addOutlier(PlanReport& report, const RemovedOutlier& outlier) {
  ++report.outliers.removed;
  if (report.outliers.points.size() < kMaxListedOutliers) report.outliers.points.push_back(outlier);
}

// kPaper: radius about z far from the median radius (the paper's cylinder stands on z).
FitStageResult radialOutliers(const Points3& points, const filters::RadialOutlierConfig& config,
                              PlanReport& report) {
  filters::RadialOutlierResult radial = filters::findRadialOutliers(points, config);
  report.outliers.radial = config;
  report.outliers.median_radius = radial.median_radius;
  report.outliers.sigma = radial.sigma;
  report.outliers.threshold = radial.threshold;
  for (const std::size_t i : radial.outliers)
    addOutlier(report, {i, points[i], radial.radius[i] - radial.median_radius,
                        std::abs(radial.radius[i] - radial.median_radius) / radial.sigma});
  FitStageResult out;
  out.kept = std::move(radial.inliers);
  out.axis = config.axis;
  return out;
}

// Sparse targets on a scanned surface: the points farther from its local fits than 5 robust sigmas (as the
// cylinder's automatic threshold), or farther than the scan's distance limit from any scan point.
struct SurfaceOutliers {
  std::vector<std::size_t> inliers, outliers;
  std::vector<double> distance;  // of every point to the fitted surface
  double sigma = 0.0, threshold = 0.0;
};

SurfaceOutliers findSurfaceOutliers(const Points3& points, const surface::SurfaceNormal& surface) {
  SurfaceOutliers out;
  const std::vector<surface::SurfaceEstimate> fits = surface.localFits(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool far = (fits[i].nearest - points[i]).norm() > surface.maxDistance();
    out.distance.push_back(far ? std::numeric_limits<double>::infinity()
                               : (fits[i].projected - points[i]).norm());
  }
  std::vector<double> near;
  for (const double d : out.distance)
    if (std::isfinite(d)) near.push_back(d);
  if (near.size() * 2 <
      points.size()) {  // most of the points off the scan: not its workpiece; the poses say so
    out.inliers.resize(points.size());
    std::iota(out.inliers.begin(), out.inliers.end(), std::size_t{0});
    out.distance.assign(points.size(), 0.0);
    return out;
  }
  out.sigma = fitting::noiseFromSurfaceDistances(near);
  out.threshold = fitting::kThresholdSigmas * out.sigma;
  for (std::size_t i = 0; i < points.size(); ++i)
    (out.distance[i] <= out.threshold ? out.inliers : out.outliers).push_back(i);
  return out;
}

// Any surface: no axis to recover. Sparse targets: the points off the scanned surface are outliers; dense
// input is kept as measured (a local fit per point would cost more than the plan).
FitStageResult surfaceOutliers(const Points3& points, const surface::SurfaceNormal& surface,
                               std::size_t dense_points, PlanReport& report) {
  FitStageResult out;
  out.has_axis = false;
  out.all_kept = dense_points > 0 && points.size() > dense_points;
  if (out.all_kept) return out;
  const SurfaceOutliers off = findSurfaceOutliers(points, surface);
  report.outliers.threshold = off.threshold;
  for (const std::size_t i : off.outliers)
    addOutlier(report, {i, points[i], off.distance[i], off.distance[i] / off.sigma});
  if (off.sigma > 0.0)
    for (const std::size_t i : off.inliers) out.residuals.push_back(off.distance[i]);
  out.kept = off.inliers;
  return out;
}

// kRobust: off the recovered cylinder's surface; the outliers' sigmas in the threshold's robust sigma.
FitStageResult cylinderOutliers(const Points3& points, const fitting::CylinderFitConfig& config,
                                PlanReport& report) {
  fitting::CylinderFitResult fit = fitting::fitCylinder(points, nullptr, config);
  report.cylinder = fit.model;
  report.cylinder_hypotheses = fit.hypotheses;
  report.cylinder_wide_radius = fit.wide_radius;
  report.outliers.threshold = fit.model.threshold;
  const double sigma = fitting::thresholdSigma(fit.model.threshold);
  std::vector<bool> inlier(points.size(), false);
  for (const std::size_t i : fit.inliers) inlier[i] = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (inlier[i]) continue;
    const double d = fit.model.signedDistance(points[i]);
    addOutlier(report, {i, points[i], d, std::abs(d) / sigma});
  }
  FitStageResult out;
  out.residuals.reserve(fit.inliers.size());
  for (const std::size_t i : fit.inliers) out.residuals.push_back(fit.model.signedDistance(points[i]));
  out.kept = std::move(fit.inliers);
  out.axis = fit.model.axis;
  return out;
}

}  // namespace

FitStageResult fitModel(const Points3& points, const FitStageConfig& config,
                        const surface::SurfaceNormal* surface, PlanReport& report) {
  if (config.method == Method::kPaper) {
    FitStageResult out = radialOutliers(points, config.outliers, report);
    out.has_axis = config.normal != NormalKind::kSurface;
    return out;
  }
  if (config.normal == NormalKind::kSurface) {
    if (!surface) throw ConfigError("the surface normals need the scan's surface; expected a SurfaceNormal");
    return surfaceOutliers(points, *surface, config.dense_points, report);
  }
  return cylinderOutliers(points, config.cylinder, report);
}

}  // namespace spacecurve::planner
