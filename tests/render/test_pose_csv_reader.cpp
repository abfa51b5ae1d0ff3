// readPoseCsv: the pose CSV of writePoseCsv read back (a helix, hand-built frames), closure, bad files.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/writers/pose_csv.h"
#include "spacecurve/writers/pose_csv_reader.h"
#include "support/scratch_dir.h"

namespace {
namespace fs = std::filesystem;
using spacecurve::poses::Pose;

// Poses on the helix (r cos t, r sin t, c t): k the unit tangent, b radial outwards, m = b x k.
std::vector<Pose> helix(std::size_t n, double last_u) {
  std::vector<Pose> poses(n);
  const double r = 30.0, c = 4.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.37 * static_cast<double>(i);
    const Eigen::Vector3d b(std::cos(t), std::sin(t), 0.0);
    const Eigen::Vector3d k = Eigen::Vector3d(-r * std::sin(t), r * std::cos(t), c).normalized();
    poses[i].world_T_tool.linear().col(0) = k;
    poses[i].world_T_tool.linear().col(1) = b.cross(k);
    poses[i].world_T_tool.linear().col(2) = b;
    poses[i].world_T_tool.translation() = Eigen::Vector3d(r * std::cos(t), r * std::sin(t), c * t);
    poses[i].segment = i / 4;
    poses[i].u = static_cast<double>(i % 4) / 4.0;
    poses[i].s = std::hypot(r, c) * t;
  }
  poses.back().u = last_u;
  return poses;
}

class PoseCsvReader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("pose_reader"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "poses.csv").string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path dir_;
};

TEST_F(PoseCsvReader, ReadsBackEveryPoseExactly) {
  const auto poses = helix(23, 0.0);
  std::ostringstream csv;
  spacecurve::writers::writePoseCsv(csv, poses);
  const auto table = spacecurve::writers::readPoseCsv(write(csv.str()));
  ASSERT_EQ(table.poses.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(table.poses[i].world_T_tool.isApprox(poses[i].world_T_tool, 0.0))
        << i;  // shortest round-trip text
    EXPECT_EQ(table.poses[i].segment, poses[i].segment);
    EXPECT_EQ(table.poses[i].u, poses[i].u);
    EXPECT_EQ(table.poses[i].s, poses[i].s);
  }
  EXPECT_FALSE(table.closed);  // an open curve ends on its last target, u = 0
}

TEST_F(PoseCsvReader, ClosedWhenTheLastPoseIsInsideAnInterval) {
  std::ostringstream csv;
  spacecurve::writers::writePoseCsv(csv, helix(12, 0.75));
  EXPECT_TRUE(spacecurve::writers::readPoseCsv(write(csv.str())).closed);
}

TEST_F(PoseCsvReader, ColumnsByNameExtraColumnsIgnored) {
  // Another column order, an extra time column, no quaternion, CRLF line ends.
  const std::string text =
      "t,bx,by,bz,x,y,z,kx,ky,kz,mx,my,mz\r\n"
      "0.5,0,0,1,1,2,3,1,0,0,0,1,0\r\n"
      "0.75,1,0,0,4,5,6,0,1,0,0,0,1\r\n";
  const auto table = spacecurve::writers::readPoseCsv(write(text));
  ASSERT_EQ(table.poses.size(), 2U);
  EXPECT_EQ(table.poses[0].position(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(table.poses[1].position(), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(table.poses[1].k(), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(table.poses[1].m(), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(table.poses[1].b(), Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE(table.closed);  // no u column
}

TEST_F(PoseCsvReader, BadFilesNameFileLineAndWhat) {
  const std::string header = std::string(spacecurve::writers::kPoseCsvHeader) + "\n";
  const std::string good = "0,0,0,0,1,2,3,1,0,0,0,1,0,0,0,1,1,0,0,0\n";
  struct Case {
    std::string text, message;
  } cases[] = {
      {"", "file is empty"},
      {header, "header only"},
      {"x,y,z\n1,2,3\n", ":1: no column 'kx'"},
      {header + good + "0,0,0,0,1,2,3,1,0,0,0,1,0,0,0,1\n", ":3: 16 fields; expected 20"},
      {header + "0,0,0,0,1,2,x3,1,0,0,0,1,0,0,0,1,1,0,0,0\n",
       ":2: column 13: 'x3' in column 'z'; expected a finite number"},
      {header + "0,0,0,0,1,2,3,2,0,0,0,1,0,0,0,1,1,0,0,0\n",
       ":2: frame axis k has length 2.000000; expected a unit vector"},
      {header + "0,0,0,0,1,2,inf,1,0,0,0,1,0,0,0,1,1,0,0,0\n", "expected a finite number"},
      // Issue 17: a segment cast to size_t from 1e300 or -1 was undefined; a 10 MB field was echoed whole.
      {header + "0,1e300,0,0,1,2,3,1,0,0,0,1,0,0,0,1,1,0,0,0\n",
       ":2: '1e300' in column 'segment'; expected a whole number >= 0"},
      {header + "0,-1,0,0,1,2,3,1,0,0,0,1,0,0,0,1,1,0,0,0\n",
       ":2: '-1' in column 'segment'; expected a whole number >= 0"},
      {header + "0,0,0,0,1,2," + std::string(1000000, '9') + "x,1,0,0,0,1,0,0,0,1,1,0,0,0\n",
       "...' (1000001 bytes) in column 'z'"},
  };
  for (const auto& c : cases) {
    const std::string path = write(c.text);
    try {
      spacecurve::writers::readPoseCsv(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const spacecurve::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0U) << e.what();
    }
  }
  EXPECT_THROW(spacecurve::writers::readPoseCsv((dir_ / "missing.csv").string()), spacecurve::InputError);
}

}  // namespace
