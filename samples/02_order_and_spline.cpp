// Example 2: the paper's Table 1 as a PCL cloud, cleaned, ordered and joined by a spline with the
// PCL-style classes: CylinderSegmentation (outliers), DuplicateMerge, CurveOrdering, SplineFitting.
//   02_order_and_spline samples/seed_table1.tsv
#include <cstdio>

#include <pcl/filters/extract_indices.h>
#include <pcl/point_types.h>

#include "spacecurve/curves/curve_ordering_estimator.h"
#include "spacecurve/filters/duplicate_merge.h"
#include "spacecurve/fitting/cylinder_segmentation.h"
#include "spacecurve/fitting/spline_fitting_estimator.h"
#include "spacecurve/io/point_reader.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s targets.tsv\n", argv[0]);
    return 2;
  }
  const spacecurve::io::PointSet set = spacecurve::io::readPoints(argv[1]);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : set.points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));

  // 1. The cylinder the targets lie on; points off its surface are outliers.
  spacecurve::fitting::CylinderSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(cloud);
  auto inliers = std::make_shared<pcl::PointIndices>();
  spacecurve::fitting::CylinderModel model;
  seg.segment(*inliers, model);

  // 2. Targets seen twice (overlapping views) become one.
  spacecurve::filters::DuplicateMerge<pcl::PointXYZ> merge;
  merge.setInputCloud(cloud);
  merge.setIndices(inliers);
  auto targets = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  merge.filter(*targets);

  // 3. Travel order along the curve, counter-clockwise about the recovered axis.
  spacecurve::curves::CurveOrdering<pcl::PointXYZ> ordering;
  ordering.setInputCloud(targets);
  ordering.setAxis(model.axis);
  auto order = std::make_shared<pcl::Indices>();
  const bool closed = ordering.compute(*order);

  // 4. The interpolating cubic spline through them (periodic when the curve closes).
  spacecurve::fitting::SplineFitting<pcl::PointXYZ> fitting;
  fitting.setInputCloud(targets);
  fitting.setIndices(order);
  fitting.setClosed(closed);
  const spacecurve::curves::CubicSpline3 spline = fitting.fit();

  std::printf("%zu points, %zu outlier(s), %zu duplicate(s) merged, %zu targets, %s, spline length %.2f\n",
              cloud->size(), cloud->size() - inliers->indices.size(), merge.getMergedCount(), targets->size(),
              closed ? "closed" : "open", spline.length());
  return 0;
}
