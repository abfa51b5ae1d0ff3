// io::writePoints and the attribute readers: what is written is read back, per format, to its precision.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/point_reader.h"
#include "spacecurve/io/point_writer.h"
#include "support/scratch_dir.h"

namespace spacecurve::io {
namespace {
namespace fs = std::filesystem;

PointSet sample() {
  PointSet set;
  set.points = {{0.1, -2.5, 1e-3}, {1234.5678, 0, -7}, {3, 4, 5}};
  set.normals = {{0, 0, 1}, {0.6, 0.8, 0}, {-1, 0, 0}};
  set.intensity = {0.5f, 100.f, 4095.f};
  set.rgb = {{255, 0, 7}, {1, 2, 3}, {128, 64, 32}};
  set.group.assign(3, 0);
  return set;
}

class PointWriter : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("writer"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PointWriter, EveryFormatReadsBackWithItsFields) {
  const PointSet set = sample();
  ReadOptions read;
  read.attributes = true;
  struct Case {
    std::string name;
    WriteOptions options;
    bool float32, attributes;
  };
  for (const Case& c :
       std::vector<Case>{{"a.csv", {}, false, true},
                         {"a.tsv", {}, false, true},
                         {"a.txt", {}, false, true},
                         {"a.xyz", {}, false, false},
                         {"a.pcd", {PcdFormat::kAscii, PlyFormat::kBinary}, true, true},
                         {"b.pcd", {PcdFormat::kBinary, PlyFormat::kBinary}, true, true},
                         {"c.pcd", {PcdFormat::kBinaryCompressed, PlyFormat::kBinary}, true, true},
                         {"a.ply", {PcdFormat::kBinary, PlyFormat::kAscii}, true, true},
                         {"b.ply", {PcdFormat::kBinary, PlyFormat::kBinary}, true, true}}) {
    SCOPED_TRACE(c.name);
    const std::string path = (dir_ / c.name).string();
    writePoints(set, path, c.options);
    const PointSet back = readPoints(path, read);
    ASSERT_EQ(back.points.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        if (c.float32)
          EXPECT_EQ(back.points[i][k], static_cast<double>(static_cast<float>(set.points[i][k])));
        else
          EXPECT_EQ(back.points[i][k], set.points[i][k]);  // the shortest decimal of a double is exact
      }
    EXPECT_EQ(back.single_precision, c.float32);
    if (!c.attributes) {
      EXPECT_TRUE(back.normals.empty() && back.intensity.empty() && back.rgb.empty());
      continue;
    }
    ASSERT_EQ(back.normals.size(), 3u);
    const Eigen::Vector3d n1 = c.float32
                                   ? Eigen::Vector3d(static_cast<float>(0.6), static_cast<float>(0.8), 0)
                                   : Eigen::Vector3d(0.6, 0.8, 0);
    EXPECT_EQ(back.normals[1], n1);
    EXPECT_EQ(back.intensity, set.intensity);
    EXPECT_EQ(back.rgb, set.rgb);
  }
}

TEST_F(PointWriter, UnknownExtensionWritesNothing) {
  EXPECT_THROW(writePoints(sample(), (dir_ / "a.las").string()), OutputError);
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_THROW(parsePcdFormat("zip"), ConfigError);
  EXPECT_THROW(parsePlyFormat("binary_big_endian"), ConfigError);
}

TEST(TextAttributes, ReadByHeaderNameOnlyWhenAsked) {
  const std::string text = "x,y,z,normal_x,normal_y,normal_z,i,red,green,blue\n1,2,3,0,0,1,7.5,10,20,30\n";
  ReadOptions read;
  EXPECT_TRUE(parseTextPoints(text, "t.csv", read).normals.empty());  // planning reads x,y,z only
  read.attributes = true;
  const PointSet set = parseTextPoints(text, "t.csv", read);
  ASSERT_EQ(set.normals.size(), 1u);
  EXPECT_EQ(set.normals[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(set.intensity, std::vector<float>{7.5f});
  EXPECT_EQ(set.rgb[0], (std::array<std::uint8_t, 3>{10, 20, 30}));
  try {
    parseTextPoints("x y z r g b\n1 2 3 0 256 0\n", "c.txt", read);
    FAIL() << "a colour of 256 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "c.txt:2: column 9: colour '256' is out of range; expected an integer 0-255");
  }
}

}  // namespace
}  // namespace spacecurve::io
