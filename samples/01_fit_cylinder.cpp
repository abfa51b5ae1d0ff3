// Example 1: the mug of PCL's cylinder tutorial scene, found with spacecurve::fitting::CylinderSegmentation.
//   01_fit_cylinder table_scene_mug_stereo_textured.pcd
// (the scan is not in this repository: PCL publishes it as test/table_scene_mug_stereo_textured.pcd in
// PointCloudLibrary/pcl, https://github.com/PointCloudLibrary/pcl)
// The table and the wall are removed first (fitting::removeDominantPlanes), then the cylinder is fitted
// to what is left, seen from the camera: the mug's outer wall, radius 0.0414 m (its camera-facing points lie
// 41-42 mm from the axis; its inside, seen through the opening, 35-36 mm: without the viewpoint one fit of
// both gives 0.0386 m).
#include <cstdio>

#include <pcl/ModelCoefficients.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "spacecurve/common/pcl_conversions.h"
#include "spacecurve/fitting/cylinder_segmentation.h"
#include "spacecurve/fitting/plane_removal.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s scene.pcd\n", argv[0]);
    return 2;
  }
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  if (pcl::io::loadPCDFile(argv[1], *cloud) != 0) return 3;

  // The plane removal works on plain points; keep the finite ones and remember their cloud indices.
  pcl::Indices finite;
  const spacecurve::Points3 points = spacecurve::toPoints3(*cloud, nullptr, &finite);
  spacecurve::fitting::PlaneRemovalConfig planes;
  planes.max_planes = 2;  // the table and the wall behind it
  const auto removed = spacecurve::fitting::removeDominantPlanes(points, planes);
  auto rest = std::make_shared<pcl::Indices>();
  for (const std::size_t k : removed.kept) rest->push_back(finite[k]);

  spacecurve::fitting::CylinderSegmentation<pcl::PointXYZRGBA> seg;
  seg.setInputCloud(cloud);
  seg.setIndices(rest);
  seg.setRadiusLimits(0.0, 0.1);  // a mug, not the room
  // The camera: an organized cloud's sensor origin. The mug's inside, seen through its opening, faces away
  // from it and is not the mug's outer wall.
  seg.setViewPoint(cloud->sensor_origin_[0], cloud->sensor_origin_[1], cloud->sensor_origin_[2]);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;  // SACMODEL_CYLINDER's layout: point on axis, axis direction, radius
  seg.segment(inliers, c);
  if (inliers.indices.empty()) {
    std::fprintf(stderr, "%s\n", seg.getLastFailure().c_str());
    return 4;
  }
  std::printf(
      "points %zu, planes removed %zu, cylinder radius %.4f m, axis (%.3f, %.3f, %.3f), %zu inliers\n",
      cloud->size(), removed.planes.size(), c.values[6], c.values[3], c.values[4], c.values[5],
      inliers.indices.size());
  return 0;
}
