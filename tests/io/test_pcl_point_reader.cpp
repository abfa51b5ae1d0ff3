#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/point_reader.h"
#include "support/scratch_dir.h"
#include "support/shared_data.h"

namespace spacecurve::io {
namespace {

class PclPointReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = spacecurve::test::scratchDir("pcl");
    // An organized 4x3 cloud with two NaN holes.
    cloud_.width = 4;
    cloud_.height = 3;
    cloud_.is_dense = false;
    for (int i = 0; i < 12; ++i) cloud_.push_back(pcl::PointXYZ(0.5f * i, -1.25f * i, 2.0f + i));
    cloud_.width = 4;
    cloud_.height = 3;
    cloud_[5].x = std::numeric_limits<float>::quiet_NaN();
    cloud_[9].z = std::numeric_limits<float>::infinity();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void expectCloud(const PointSet& set) const {
    ASSERT_EQ(set.points.size(), 10u);
    EXPECT_EQ(set.nan_dropped, 2u);
    EXPECT_EQ(set.points[0], Eigen::Vector3d(0, 0, 2));
    EXPECT_EQ(set.points[5], Eigen::Vector3d(0.5 * 6, -1.25 * 6, 8));  // after the hole at 5
  }

  std::filesystem::path dir_;
  pcl::PointCloud<pcl::PointXYZ> cloud_;
};

TEST_F(PclPointReader, ReadsAsciiBinaryAndCompressedPcdDroppingNaN) {
  const std::string ascii = (dir_ / "a.pcd").string(), binary = (dir_ / "b.pcd").string(),
                    compressed = (dir_ / "c.pcd").string();
  pcl::io::savePCDFileASCII(ascii, cloud_);
  pcl::io::savePCDFileBinary(binary, cloud_);
  pcl::io::savePCDFileBinaryCompressed(compressed, cloud_);
  for (const auto& path : {ascii, binary, compressed}) expectCloud(readPoints(path));
}

TEST_F(PclPointReader, ReadsPly) {
  const std::string path = (dir_ / "a.ply").string();
  pcl::io::savePLYFileBinary(path, cloud_);
  expectCloud(readPoints(path));
}

TEST_F(PclPointReader, ReadsDoublePrecisionFields) {
  const std::string path = (dir_ / "d.pcd").string();
  std::ofstream(path) << "VERSION .7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                         "VIEWPOINT 1 2 3 1 0 0 0\nPOINTS 2\nDATA ascii\n0.1234567890123 2 3\n4 5 6\n";
  const PointSet set = readPoints(path);
  ASSERT_EQ(set.points.size(), 2u);
  EXPECT_EQ(set.points[0].x(), 0.1234567890123);
  ASSERT_TRUE(set.viewpoint.has_value());
  EXPECT_EQ(*set.viewpoint, Eigen::Vector3d(1, 2, 3));
}

TEST_F(PclPointReader, RejectsGarbageAndCloudsWithoutXyz) {
  const std::string garbage = (dir_ / "g.pcd").string();
  std::ofstream(garbage) << "this is not a pcd file\n\x01\x02";
  EXPECT_THROW(readPoints(garbage), InputError);
  const std::string no_xyz = (dir_ / "n.pcd").string();
  std::ofstream(no_xyz)
      << "VERSION .7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
         "POINTS 1\nDATA ascii\n1 2 3\n";
  try {
    readPoints(no_xyz);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no field 'x'"), std::string::npos) << e.what();
  }
}

TEST_F(PclPointReader, RejectsTruncatedAndLyingPcdHeaders) {
  const std::string binary = (dir_ / "b.pcd").string();
  pcl::io::savePCDFileBinary(binary, cloud_);
  const auto full = std::filesystem::file_size(binary);
  std::filesystem::resize_file(binary, full - 20);
  EXPECT_THROW(readPoints(binary), InputError);
  const std::string compressed = (dir_ / "c.pcd").string();
  pcl::io::savePCDFileBinaryCompressed(compressed, cloud_);
  std::filesystem::resize_file(compressed, std::filesystem::file_size(compressed) - 5);
  EXPECT_THROW(readPoints(compressed), InputError);
  const std::string lying = (dir_ / "l.pcd").string();
  std::ofstream(lying) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\n"
                          "POINTS 5\nDATA ascii\n1 2 3\n4 5 6\n";
  try {
    readPoints(lying);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("header says 5 points, file has 2"), std::string::npos) << e.what();
  }
  const std::string faces = (dir_ / "f.ply").string();
  std::ofstream(faces) << "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                          "end_header\n3 0 1 2\n";
  EXPECT_THROW(readPoints(faces), InputError);
}

// Found by fuzz_pcd_reader (tests/fuzz/corpus/pcd_reader/regress_*): a header line of one space made PCL's
// PCDReader dereference a null pointer (SEGV). The header check now refuses it first.
TEST_F(PclPointReader, HeaderLineOfWhiteSpaceIsAnErrorNotACrash) {
  const std::string path = (dir_ / "s.pcd").string();
  std::ofstream(path) << " \nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 6\nDATA ascii\n1 2 3\n1 2 3\n1 2 3\n"
                         "1 2 3\n1 2 3\n1 2 3\n";
  try {
    readPoints(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.pcd:1: column 1: header line starts with white space; expected"),
              std::string::npos)
        << e.what();
  }
  // The second crash: a first line of only "\r" (a CRLF file's blank line), also white space to PCL.
  const std::string cr = (dir_ / "cr.pcd").string();
  std::ofstream(cr, std::ios::binary)
      << "\r\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n";
  EXPECT_THROW(readPoints(cr), InputError);
  for (const char* name : {"regress_header_white_space_line_segv.pcd", "regress_header_cr_line_segv.pcd",
                           "regress_header_vt_line_segv.pcd"})
    EXPECT_THROW(readPoints(std::string(SPACECURVE_SAMPLES_DIR) + "/../tests/fuzz/corpus/pcd_reader/" + name),
                 InputError);
}

// Found while minimising that input: PCL keeps an ASCII row with the wrong number of values, or a '#' row,
// as a point of zeros. Such rows are now errors naming their line.
TEST_F(PclPointReader, AsciiRowsWithTheWrongValueCountAreErrorsNotZeroPoints) {
  const std::string header =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA "
      "ascii\n";
  const std::string short_row = (dir_ / "short.pcd").string(), comment = (dir_ / "comment.pcd").string();
  std::ofstream(short_row) << header << "1 2 3\n4 5\n7 8 9\n";
  std::ofstream(comment) << header << "1 2 3\n# 4 5\n7 8 9\n";
  for (const auto& [path, what] :
       {std::pair{short_row, std::string("short.pcd:11: data row has 2 values; expected 3")},
        std::pair{comment, std::string("comment.pcd:11: data row has 3 values (a comment); expected 3")}}) {
    try {
      readPoints(path);
      ADD_FAILURE() << "expected an InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

TEST(PclSample, ReadsTheMugSceneAndCountsItsHoles) {
  const std::string path = test::mugScan();
  SPACECURVE_SKIP_IF_ABSENT(path);
  const PointSet set = readPoints(path);
  EXPECT_EQ(set.points.size() + set.nan_dropped, 640u * 480u);
  EXPECT_GT(set.nan_dropped, 0u);
  for (const auto& p : set.points) ASSERT_TRUE(p.allFinite());
}

}  // namespace

namespace {

// A fuzz regression input that PCL's header parser would read past DATA into a second field list: through
// PCL (attributes, as `convert` reads) one error line naming `expected`; through the memory-mapped path (the
// planner) an error or points, never a crash.
void expectHeaderKeywordRefused(const std::string& name, const std::string& expected) {
  const std::string path = std::string(SPACECURVE_SAMPLES_DIR) + "/../tests/fuzz/corpus/pcd_reader/" + name;
  ReadOptions with_attributes;
  with_attributes.attributes = true;
  try {
    readPoints(path, with_attributes);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  try {
    readPoints(path);
  } catch (const InputError&) {
  }
}

}  // namespace

// Found by fuzz_pcd_reader: a body starting with the legacy keyword COLUMNS became a second field list and
// PCDReader::read crashed (SIGSEGV; allocation-size-too-big under ASan). With the byte changed ("XOLUMNS")
// PCL reads the file; the header check refuses the keyword first.
TEST_F(PclPointReader, BinaryBodyStartingWithAHeaderKeywordIsAnErrorNotACrash) {
  expectHeaderKeywordRefused("regress_binary_body_starts_with_columns.pcd",
                             ":12: column 1: binary data reads as the header keyword COLUMNS");
}

// The same after an empty line, which PCL skips: found by fuzz_pcd_reader after the first fix, which looked
// only at the body's first bytes.
TEST_F(PclPointReader, BinaryBodyWithAHeaderKeywordAfterAnEmptyLineIsAnErrorNotACrash) {
  expectHeaderKeywordRefused("regress_binary_body_blank_line_then_columns.pcd",
                             ":13: column 1: binary data reads as the header keyword COLUMNS");
}

}  // namespace spacecurve::io
