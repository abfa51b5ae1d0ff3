// Between the library's point sets (Points3, io::PointSet) and pcl::PointCloud, both ways.
#include <limits>

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "spacecurve/common/pcl_conversions.h"
#include "spacecurve/io/pcl_conversions.h"

namespace spacecurve::io {
namespace {

TEST(PclConversions, Points3RoundTripAndFiniteIndices) {
  const Points3 points{{1.5, -2.25, 3.0}, {0.1, 0.2, 0.3}, {-4, 5, 6}};
  const pcl::PointCloud<pcl::PointXYZRGBNormal> cloud =
      spacecurve::toPointCloud<pcl::PointXYZRGBNormal>(points);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_EQ(cloud[1].x, 0.1f);
  EXPECT_EQ(spacecurve::toPoints3(cloud)[0], points[0]);  // exact where the value is a float

  pcl::PointCloud<pcl::PointXYZ> holes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& p :
       {pcl::PointXYZ(nan, 0, 0), pcl::PointXYZ(1, 2, 3), pcl::PointXYZ(4, nan, 6), pcl::PointXYZ(7, 8, 9)})
    holes.push_back(p);
  pcl::Indices source;
  EXPECT_EQ(spacecurve::toPoints3(holes, nullptr, &source), (Points3{{1, 2, 3}, {7, 8, 9}}));
  EXPECT_EQ(source, (pcl::Indices{1, 3}));
  const pcl::Indices picked{3, 0, 1};
  EXPECT_EQ(spacecurve::toPoints3(holes, &picked, &source), (Points3{{7, 8, 9}, {1, 2, 3}}));
  EXPECT_EQ(source, (pcl::Indices{3, 1}));
}

// Attributes go where the point type has them, and come back as the readers give them.
TEST(PclConversions, PointSetAttributesBothWays) {
  PointSet set;
  set.points = {{1, 2, 3}, {4, 5, 6}};
  set.normals = {{0, 0, 1}, {0, 1, 0}};
  set.intensity = {10.5f, 20.f};
  set.rgb = {{{255, 128, 0}}, {{1, 2, 3}}};
  set.viewpoint = Eigen::Vector3d(0.5, 0, 2);
  const auto rich = toPointCloud<pcl::PointXYZRGBNormal>(set);
  EXPECT_EQ(rich[0].normal_z, 1.f);
  EXPECT_EQ(rich[0].r, 255);
  EXPECT_EQ(rich[0].g, 128);
  EXPECT_EQ(rich[1].b, 3);
  EXPECT_EQ(rich[0].a, 255);
  EXPECT_EQ(rich.sensor_origin_.head<3>(), Eigen::Vector3f(0.5f, 0.f, 2.f));
  const auto with_intensity = toPointCloud<pcl::PointXYZINormal>(set);
  EXPECT_EQ(with_intensity[0].intensity, 10.5f);
  EXPECT_EQ(with_intensity[1].normal_y, 1.f);

  PointSet back = toPointSet(rich, "rich");
  EXPECT_EQ(back.points, set.points);
  EXPECT_EQ(back.normals, set.normals);
  EXPECT_EQ(back.rgb, set.rgb);
  EXPECT_TRUE(back.intensity.empty());  // PointXYZRGBNormal has no intensity
  ASSERT_TRUE(back.viewpoint.has_value());
  EXPECT_EQ(*back.viewpoint, Eigen::Vector3d(0.5, 0, 2));
  EXPECT_EQ(back.source, "rich");

  pcl::PointCloud<pcl::PointXYZI> organized(2, 2);  // 2 x 2 with one hole
  for (std::size_t i = 0; i < 4; ++i) organized[i] = pcl::PointXYZI(static_cast<float>(i), 0.f, 1.f, 7.f * i);
  organized[2].z = std::numeric_limits<float>::infinity();
  const PointSet flat = toPointSet(organized);
  EXPECT_EQ(flat.points, (Points3{{0, 0, 1}, {1, 0, 1}, {3, 0, 1}}));
  EXPECT_EQ(flat.intensity, (std::vector<float>{0.f, 7.f, 21.f}));
  EXPECT_EQ(flat.nan_dropped, 1u);
  EXPECT_TRUE(flat.normals.empty());
  EXPECT_FALSE(flat.viewpoint.has_value());
  EXPECT_TRUE(flat.organized);
  EXPECT_FALSE(back.organized);
  EXPECT_TRUE(toPointSet(organized, "x", false).intensity.empty());
}

}  // namespace
}  // namespace spacecurve::io
