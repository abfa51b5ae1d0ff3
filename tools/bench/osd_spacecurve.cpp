// spacecurve as `spacecurve fit-cylinder [--all] --radius-max 0.1` runs it: plane removal "auto", then
// fitCylinder (the top cylinder) or fitCylinders (every cylinder, best first).
#include <chrono>

#include "osd_tools.h"
#include "spacecurve/common/error.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/fitting/cylinder_segmentation.h"
#include "spacecurve/fitting/plane_removal.h"

namespace spacecurve::bench {

ToolRun runSpacecurve(const Points3& points, std::uint64_t seed, bool all, int threads) {
  ToolRun run;
  const auto start = std::chrono::steady_clock::now();
  fitting::PlaneRemovalConfig planes = fitting::PlaneRemovalConfig::automatic();
  planes.seed = seed;
  planes.num_threads = threads;
  const fitting::PlaneRemovalResult removed = fitting::removeDominantPlanes(points, planes);
  Points3 kept;
  kept.reserve(removed.kept.size());
  for (const std::size_t i : removed.kept) kept.push_back(points[i]);
  fitting::CylinderFitConfig config;
  config.radius_max = kRadiusMax;
  config.seed = seed;
  config.num_threads = threads;
  config.viewpoint = Eigen::Vector3d::Zero();  // as the CLI's --viewpoint auto: the scans are organized
  std::vector<fitting::CylinderFitResult> fits;
  try {
    if (all) {
      fits = fitting::fitCylinders(kept, nullptr, config, 20);
    } else {
      fits.push_back(fitting::fitCylinder(kept, nullptr, config));
    }
  } catch (const Error& e) {
    run.error = e.what();
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& f : fits) {
    Reported r;
    r.axis = f.model.axis;
    r.radius = f.model.radius;
    for (const std::size_t i : f.inliers) r.inliers.push_back(removed.kept[i]);
    run.cylinders.push_back(std::move(r));
  }
  return run;
}

ToolRun runSpacecurveGivenNormals(const Points3& points, const Points3& normals, int threads) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    pcl::PointNormal p;
    p.x = float(points[i].x());
    p.y = float(points[i].y());
    p.z = float(points[i].z());
    p.normal_x = float(normals[i].x());
    p.normal_y = float(normals[i].y());
    p.normal_z = float(normals[i].z());
    cloud->push_back(p);
  }
  ToolRun run;
  const auto start = std::chrono::steady_clock::now();
  fitting::CylinderSegmentation<pcl::PointNormal> seg;
  seg.setInputCloud(cloud);
  seg.setRadiusLimits(0.0, kRadiusMax);
  seg.setNumberOfThreads(threads);
  seg.setViewPoint(0.0f, 0.0f, 0.0f);
  try {
    const fitting::CylinderFitResult fit = seg.segment();
    Reported r;
    r.axis = fit.model.axis;
    r.radius = fit.model.radius;
    r.inliers = fit.inliers;  // every point has a finite normal: input indices are these
    run.cylinders.push_back(std::move(r));
  } catch (const Error& e) {
    run.error = e.what();
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace spacecurve::bench
