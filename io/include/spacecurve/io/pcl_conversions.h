#pragma once
/// \file pcl_conversions.h
/// \brief Between io::PointSet (what the readers return) and `pcl::PointCloud<PointT>`, for any point type
/// with x, y, z; the attributes the type holds (normals, intensity, colour) go with the points.

#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "spacecurve/common/pcl_conversions.h"
#include "spacecurve/io/point_set.h"

namespace spacecurve::io {

/// \brief The set as a cloud of PointT: x, y, z (float), and where PointT has them and the set holds them,
/// normals, intensity and colour (alpha 255); unorganized; the viewpoint as the sensor origin.
/// \code
///   spacecurve::io::ReadOptions read;
///   read.attributes = true;
///   auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBNormal>>(
///       spacecurve::io::toPointCloud<pcl::PointXYZRGBNormal>(spacecurve::io::readPoints("scan.ply", read)));
/// \endcode
template <typename PointT>
pcl::PointCloud<PointT> toPointCloud(const PointSet& set) {
  pcl::PointCloud<PointT> cloud = spacecurve::toPointCloud<PointT>(set.points);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    PointT& q = cloud[i];
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      if (!set.normals.empty()) {
        q.normal_x = static_cast<float>(set.normals[i].x());
        q.normal_y = static_cast<float>(set.normals[i].y());
        q.normal_z = static_cast<float>(set.normals[i].z());
      }
    }
    if constexpr (pcl::traits::has_intensity_v<PointT>) {
      if (!set.intensity.empty()) q.intensity = set.intensity[i];
    }
    if constexpr (pcl::traits::has_color_v<PointT>) {
      if (!set.rgb.empty()) {
        q.r = set.rgb[i][0];
        q.g = set.rgb[i][1];
        q.b = set.rgb[i][2];
        q.a = 255;
      }
    }
  }
  if (set.viewpoint) cloud.sensor_origin_.template head<3>() = set.viewpoint->template cast<float>();
  return cloud;
}

/// \brief The cloud as the readers return a file: its finite points in cloud order, the non-finite ones
/// dropped and counted (`nan_dropped`), one group; with `attributes`, the normals, intensity and colour
/// PointT holds; a sensor origin other than 0 as the viewpoint; `source` names it in messages.
template <typename PointT>
PointSet toPointSet(const pcl::PointCloud<PointT>& cloud, const std::string& source = "point cloud",
                    bool attributes = true) {
  PointSet set;
  set.source = source;
  set.single_precision = true;
  set.points.reserve(cloud.size());
  for (const PointT& p : cloud) {
    if (!isFinitePoint(p)) {
      ++set.nan_dropped;
      continue;
    }
    set.points.emplace_back(p.x, p.y, p.z);
    if (!attributes) continue;
    if constexpr (pcl::traits::has_normal_v<PointT>)
      set.normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
    if constexpr (pcl::traits::has_intensity_v<PointT>) set.intensity.push_back(p.intensity);
    if constexpr (pcl::traits::has_color_v<PointT>) set.rgb.push_back({p.r, p.g, p.b});
  }
  const Eigen::Vector3d origin = cloud.sensor_origin_.template head<3>().template cast<double>();
  if (origin.squaredNorm() > 0.0) set.viewpoint = origin;
  set.organized = cloud.height > 1;
  return set;
}

}  // namespace spacecurve::io
