#include <random>

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "spacecurve/common/error.h"
#include "spacecurve/common/point_types.h"
#include "spacecurve/filters/surface_distance_filter.h"
#include "spacecurve/fitting/cylinder_segmentation.h"
#include "support/cylinder_scenes.h"

namespace spacecurve::fitting {
namespace {

template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr toCloud(const test::Scene& scene, const test::TrueCylinder& truth) {
  auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
  for (const auto& p : scene.points) {
    PointT q;
    q.x = static_cast<float>(p.x());
    q.y = static_cast<float>(p.y());
    q.z = static_cast<float>(p.z());
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      const Eigen::Vector3d v = p - truth.axis.point;
      const Eigen::Vector3d n = (v - v.dot(truth.axis.direction) * truth.axis.direction).normalized();
      q.normal_x = static_cast<float>(n.x());
      q.normal_y = static_cast<float>(n.y());
      q.normal_z = static_cast<float>(n.z());
    }
    cloud->push_back(q);
  }
  return cloud;
}

template <typename PointT>
class CylinderSegmentationTyped : public ::testing::Test {};
using PointTypes = ::testing::Types<SPACECURVE_POINT_TYPES>;
TYPED_TEST_SUITE(CylinderSegmentationTyped, PointTypes);

TYPED_TEST(CylinderSegmentationTyped, SegmentsAndFiltersByIndices) {
  std::mt19937 rng(12);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 40.0, 15.0, 4.0);
  test::Scene scene = test::targetCurve(truth, 100, 2 * M_PI, 25.0, 3, 0.05, 0.05, rng);
  const auto cloud = toCloud<TypeParam>(scene, truth);
  CylinderSegmentation<TypeParam> seg;
  seg.setInputCloud(cloud);
  seg.setRadiusLimits(20.0, 60.0);
  seg.setAxisPrior(Eigen::Vector3d::UnitZ(), 30.0);
  seg.setSeed(3);
  pcl::PointIndices inliers;
  CylinderModel model;
  seg.segment(inliers, model);
  // A point type with normals has them used (2-point hypotheses); the others are fitted without.
  EXPECT_EQ(seg.segment().used_normals, pcl::traits::has_normal_v<TypeParam>);
  EXPECT_LE(test::axisAngleDeg(model.axis.direction, truth.axis.direction), 0.2);
  EXPECT_NEAR(model.radius, 40.0, 0.05);
  for (const auto i : inliers.indices) EXPECT_FALSE(scene.outlier[static_cast<std::size_t>(i)]);

  // The surface filter at the model's threshold gives the same split; negative mode the outliers.
  filters::SurfaceDistanceFilter<TypeParam> filter(true);
  filter.setInputCloud(cloud);
  filter.setModel(model);
  pcl::Indices kept;
  filter.filter(kept);
  EXPECT_EQ(kept, inliers.indices);
  EXPECT_EQ(kept.size() + filter.getRemovedIndices()->size(), cloud->size());
  filter.setNegative(true);
  pcl::Indices outside;
  filter.filter(outside);
  for (const auto i : outside) EXPECT_TRUE(scene.outlier[static_cast<std::size_t>(i)]);
  EXPECT_EQ(outside.size() + kept.size(), cloud->size());

  // Indices: only the first half is used, and inliers refer to the input cloud.
  auto half = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(cloud->size()) / 2; ++i) half->push_back(i);
  seg.setIndices(half);
  const CylinderFitResult part = seg.segment();
  for (const auto i : part.inliers) EXPECT_LT(i, cloud->size() / 2);
}

TEST(CylinderSegmentation, UsesTheNormalsOfPointNormal) {
  std::mt19937 rng(4);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 30.0, 25.0, 2.0);
  const test::Scene scene = test::denseScan(truth, 3000, 3.0, 60.0, 0.02, 0.0, rng);
  CylinderSegmentation<pcl::PointNormal> seg;
  seg.setInputCloud(toCloud<pcl::PointNormal>(scene, truth));
  const CylinderFitResult result = seg.segment();
  EXPECT_TRUE(result.used_normals);
  EXPECT_LE(test::axisAngleDeg(result.model.axis.direction, truth.axis.direction), 0.05);
}

TEST(CylinderSegmentation, EmptyOrTooSmallInputIsAnError) {
  CylinderSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(std::make_shared<pcl::PointCloud<pcl::PointXYZ>>());
  EXPECT_THROW(seg.segment(), Error);
}

}  // namespace
}  // namespace spacecurve::fitting
