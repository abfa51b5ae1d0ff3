// The fast PCD path (mmap, in-place parsing) against PCL's own reader on the same files: ascii and binary,
// float and double coordinates among other fields, organized clouds with NaN holes, a viewpoint; and the
// files it must leave to the checked PCL path.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <omp.h>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "../../io/src/pcd_fast_reader.h"
#include "spacecurve/io/point_reader.h"
#include "support/scratch_dir.h"

namespace spacecurve::io {
namespace {

class PcdFastReader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("fastpcd"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // PCL's own reader, as the independent reference: finite points in file order.
  template <class PointT>
  static Points3 pclPoints(const std::string& file) {
    pcl::PointCloud<PointT> c;
    EXPECT_EQ(pcl::io::loadPCDFile<PointT>(file, c), 0);
    Points3 out;
    for (const auto& p : c)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) out.emplace_back(p.x, p.y, p.z);
    return out;
  }
  std::filesystem::path dir_;
};

TEST_F(PcdFastReader, AgreesWithPclOnAsciiAndBinaryWithOtherFieldsHolesAndAViewpoint) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-100.f, 100.f);
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  cloud.width = 50;
  cloud.height = 40;
  cloud.is_dense = false;
  cloud.resize(2000);
  for (auto& p : cloud) {
    p.x = u(rng);
    p.y = u(rng);
    p.z = u(rng);
    p.r = 10;
    p.normal_x = 1.f;
  }
  cloud[7].x = std::numeric_limits<float>::quiet_NaN();
  cloud[1999].z = std::numeric_limits<float>::quiet_NaN();
  cloud.sensor_origin_ = Eigen::Vector4f(1.f, 2.f, 3.f, 0.f);
  pcl::io::savePCDFileASCII(path("a.pcd"), cloud);
  pcl::io::savePCDFileBinary(path("b.pcd"), cloud);
  for (const std::string name : {"a.pcd", "b.pcd"}) {
    const auto fast = detail::readPcdFast(path(name));
    ASSERT_TRUE(fast.has_value()) << name << " should take the fast path";
    const Points3 want = pclPoints<pcl::PointXYZRGBNormal>(path(name));
    ASSERT_EQ(fast->points.size(), want.size()) << name;
    EXPECT_EQ(fast->points.size(), 1998u);
    EXPECT_EQ(fast->nan_dropped, 2u);
    for (std::size_t i = 0; i < want.size(); ++i) ASSERT_EQ(fast->points[i], want[i]) << name << " " << i;
    ASSERT_TRUE(fast->viewpoint.has_value());
    EXPECT_EQ(*fast->viewpoint, Eigen::Vector3d(1, 2, 3));
    const PointSet through = readPoints(path(name));  // readPoints takes the same path
    EXPECT_EQ(through.points, fast->points);
    omp_set_num_threads(1);  // rows are parsed in parallel: the same with one thread
    EXPECT_EQ(detail::readPcdFast(path(name))->points, fast->points);
    omp_set_num_threads(2);
  }
}

// Whether the file is organized (HEIGHT above 1: a range image from its sensor origin, which
// `fit-cylinder --viewpoint auto` takes as the viewpoint), on both readers.
TEST_F(PcdFastReader, SaysWhetherTheCloudIsOrganized) {
  pcl::PointCloud<pcl::PointXYZ> image(4, 3);  // WIDTH 4, HEIGHT 3
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = pcl::PointXYZ(static_cast<float>(i), 1.f, 2.f);
  pcl::PointCloud<pcl::PointXYZ> flat = image;
  flat.width = 12;
  flat.height = 1;
  pcl::io::savePCDFileBinary(path("image.pcd"), image);
  pcl::io::savePCDFileASCII(path("flat.pcd"), flat);
  pcl::io::savePCDFileBinaryCompressed(path("image_c.pcd"), image);  // PCL's reader
  EXPECT_TRUE(detail::readPcdFast(path("image.pcd"))->organized);
  EXPECT_FALSE(detail::readPcdFast(path("flat.pcd"))->organized);
  EXPECT_TRUE(readPoints(path("image_c.pcd")).organized);
  EXPECT_EQ(readPoints(path("image_c.pcd")).points.size(), 12u);
}

TEST_F(PcdFastReader, ManyBlocksWithHolesAgreeWithPclOnOneAndTwoThreads) {
  // 600,000 rows: past the one-thread limit (2^19), ten blocks of 65,536 rows; NaN holes at the first and
  // last row of a block and at the very end, closed up in order. Reference: PCL's reader.
  const std::size_t n = 600000;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    cloud[i] = pcl::PointXYZ(static_cast<float>(i), -0.25f * static_cast<float>(i), 1.5f);
  for (const std::size_t hole : {std::size_t{65535}, std::size_t{65536}, std::size_t{131071}, n - 1})
    cloud[hole].y = std::numeric_limits<float>::quiet_NaN();
  cloud.is_dense = false;
  pcl::io::savePCDFileBinary(path("many.pcd"), cloud);
  const Points3 want = pclPoints<pcl::PointXYZ>(path("many.pcd"));
  ASSERT_EQ(want.size(), n - 4);
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    const auto fast = detail::readPcdFast(path("many.pcd"));
    ASSERT_TRUE(fast.has_value());
    EXPECT_EQ(fast->nan_dropped, 4u);
    EXPECT_TRUE(fast->points == want) << threads << " threads";
    EXPECT_TRUE(fast->group.empty());
  }
  omp_set_num_threads(2);
}

TEST_F(PcdFastReader, DoubleCoordinatesInBinary) {
  std::ofstream out(path("d.pcd"), std::ios::binary);
  out << "VERSION .7\nFIELDS intensity x y z\nSIZE 2 8 8 8\nTYPE U F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  const double values[2][3] = {{1.0 / 3.0, -2.5e-7, 1e6 + 0.125}, {7, 8, 9}};
  for (const auto& v : values) {
    const std::uint16_t intensity = 5;
    out.write(reinterpret_cast<const char*>(&intensity), 2);
    out.write(reinterpret_cast<const char*>(v), 24);
  }
  out.close();
  const auto fast = detail::readPcdFast(path("d.pcd"));
  ASSERT_TRUE(fast.has_value());
  ASSERT_EQ(fast->points.size(), 2u);
  EXPECT_EQ(fast->points[0], Eigen::Vector3d(1.0 / 3.0, -2.5e-7, 1e6 + 0.125));  // exact: no float rounding
  EXPECT_EQ(fast->points[1], Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(fast->viewpoint.has_value());
}

TEST_F(PcdFastReader, LeavesIrregularFilesToThePclPath) {
  const std::string header =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\n";
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  };
  EXPECT_FALSE(detail::readPcdFast(write("short.pcd", header + "DATA ascii\n1 2 3\n4 5 6\n")));  // truncated
  EXPECT_FALSE(
      detail::readPcdFast(write("word.pcd", header + "DATA ascii\n1 2 3\n4 x 6\n7 8 9\n")));  // not a number
  EXPECT_FALSE(
      detail::readPcdFast(write("wide.pcd", header + "DATA ascii\n1 2 3\n4 5 6 7\n7 8 9\n")));  // extra field
  EXPECT_FALSE(detail::readPcdFast(
      write("lie.pcd", header + "DATA binary\n" + std::string(20, '\0'))));  // 36 bytes needed
  EXPECT_FALSE(detail::readPcdFast(write("int.pcd",
                                         "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE I I I\nCOUNT 1 1 "
                                         "1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")));
  EXPECT_FALSE(
      detail::readPcdFast(write("comp.pcd", header + "DATA binary_compressed\n" + std::string(64, '\0'))));
  // The regular version of the same file does take the fast path, and agrees with PCL.
  const std::string good = write("good.pcd", header + "DATA ascii\n1 2 3\n\n4.5 -5e-3 +6\nnan 8 9\n");
  const auto fast = detail::readPcdFast(good);
  ASSERT_TRUE(fast.has_value());
  EXPECT_EQ(fast->points, pclPoints<pcl::PointXYZ>(good));
  EXPECT_EQ(fast->nan_dropped, 1u);
}

}  // namespace
}  // namespace spacecurve::io
