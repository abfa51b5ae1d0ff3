// The PCL tutorial's real stereo scan: a mug standing on a table. Its axis must be parallel to the table's
// normal, which is measured here with PCL's own plane segmentation (an independent reference).
#include <gtest/gtest.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/common/distances.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "spacecurve/common/pcl_conversions.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/fitting/cylinder_segmentation.h"
#include "spacecurve/fitting/plane_removal.h"
#include "spacecurve/io/point_reader.h"
#include "support/shared_data.h"

namespace spacecurve::fitting {
namespace {

// Reference: the table plane by PCL's RANSAC (the largest plane below 1.5 m, as in PCL's tutorial).
Eigen::Vector3d measureTableNormal(const std::string& path) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  EXPECT_EQ(pcl::io::loadPCDFile(path, *cloud), 0);
  auto near = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *cloud)
    if (std::isfinite(p.z) && p.z < 1.5f) near->push_back(p);
  pcl::SACSegmentation<pcl::PointXYZ> plane;
  plane.setModelType(pcl::SACMODEL_PLANE);
  plane.setMethodType(pcl::SAC_RANSAC);
  plane.setDistanceThreshold(0.01);
  plane.setInputCloud(near);
  pcl::PointIndices table;
  pcl::ModelCoefficients coefficients;
  plane.segment(table, coefficients);
  EXPECT_GT(table.indices.size(), 50000u);
  if (coefficients.values.size() != 4) {
    ADD_FAILURE() << "PCL found no table plane";
    return Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d(coefficients.values[0], coefficients.values[1], coefficients.values[2]).normalized();
}

// Measured once for both tests.
Eigen::Vector3d tableNormal(const std::string& path) {
  static const Eigen::Vector3d normal = measureTableNormal(path);
  return normal;
}

TEST(MugScene, FindsTheMugUprightOnTheTable) {
  const std::string path = test::mugScan();
  SPACECURVE_SKIP_IF_ABSENT(path);
  const Eigen::Vector3d table_normal = tableNormal(path);

  // spacecurve as the library's default (no viewpoint): two planes off, radius at most 0.1 m.
  const io::PointSet set = io::readPoints(path);
  PlaneRemovalConfig planes;
  planes.max_planes = 2;
  const PlaneRemovalResult removed = removeDominantPlanes(set.points, planes);
  Points3 rest;
  for (const std::size_t i : removed.kept) rest.push_back(set.points[i]);
  CylinderFitConfig config;
  config.radius_max = 0.1;
  const CylinderFitResult mug = fitCylinder(rest, nullptr, config);
  EXPECT_GE(mug.model.radius, 0.037);
  EXPECT_LE(mug.model.radius, 0.041);
  const double angle =
      std::acos(std::min(1.0, std::abs(mug.model.axis.direction.dot(table_normal)))) * 180 / M_PI;
  EXPECT_LE(angle, 1.0);

  // Seen from the camera (the organized scan's origin, as `fit-cylinder` takes it by default): the outer
  // wall alone. Its camera-facing points lie 41-42 mm from the axis, the inside seen through the opening
  // 35-36 mm (docs/cli.md); the fit above, of both, lies between them.
  config.viewpoint = Eigen::Vector3d::Zero();
  const CylinderFitResult outer = fitCylinder(rest, nullptr, config);
  EXPECT_GE(outer.model.radius, 0.0405);
  EXPECT_LE(outer.model.radius, 0.0420);
  EXPECT_GT(outer.model.radius, mug.model.radius + 0.001);
  EXPECT_LE(std::acos(std::min(1.0, std::abs(outer.model.axis.direction.dot(table_normal)))) * 180 / M_PI,
            1.0);
}

// The same scan as a PCL user has it (colour, NaN holes, organized) through the PCL class and PCL's own
// result types: the 7 coefficients of SACMODEL_CYLINDER, read back as PCL's cylinder model reads them.
TEST(MugScene, PclClassGivesPclsCylinderCoefficients) {
  const std::string path = test::mugScan();
  SPACECURVE_SKIP_IF_ABSENT(path);
  const Eigen::Vector3d table_normal = tableNormal(path);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  ASSERT_EQ(pcl::io::loadPCDFile(path, *cloud), 0);
  ASSERT_EQ(cloud->height, 480u);
  pcl::Indices finite;
  const Points3 points = toPoints3(*cloud, nullptr, &finite);
  PlaneRemovalConfig planes;
  planes.max_planes = 2;  // the table and the wall
  auto rest = std::make_shared<pcl::Indices>();
  for (const std::size_t i : removeDominantPlanes(points, planes).kept) rest->push_back(finite[i]);

  CylinderSegmentation<pcl::PointXYZRGBA> seg;
  seg.setInputCloud(cloud);
  seg.setIndices(rest);
  seg.setRadiusLimits(0.0, 0.1);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  ASSERT_EQ(coefficients.values.size(), 7u) << seg.getLastFailure();
  const Eigen::Vector4f point(coefficients.values[0], coefficients.values[1], coefficients.values[2], 0.f);
  const Eigen::Vector4f direction(coefficients.values[3], coefficients.values[4], coefficients.values[5],
                                  0.f);
  const double radius = coefficients.values[6];
  EXPECT_GE(radius, 0.037);
  EXPECT_LE(radius, 0.041);
  const double angle =
      std::acos(std::min(1.0, std::abs(direction.head<3>().cast<double>().normalized().dot(table_normal)))) *
      180 / M_PI;
  EXPECT_LE(angle, 1.0);
  ASSERT_GT(inliers.indices.size(), 1000u);
  std::vector<double> off;  // each inlier's distance to the surface PCL's model describes
  for (const auto i : inliers.indices) {
    const auto& p = (*cloud)[static_cast<std::size_t>(i)];
    off.push_back(
        std::abs(std::sqrt(pcl::sqrPointToLineDistance(p.getVector4fMap(), point, direction)) - radius));
  }
  std::nth_element(off.begin(), off.begin() + static_cast<std::ptrdiff_t>(off.size() / 2), off.end());
  EXPECT_LE(off[off.size() / 2], 0.002);  // the median inlier within 2 mm of the surface
}

}  // namespace
}  // namespace spacecurve::fitting
