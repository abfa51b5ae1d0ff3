// Octree files: .bt written and read back holds the same occupied cells; bad files are clear InputErrors.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "spacecurve/clearance/clearance_check.h"
#include "spacecurve/clearance/octree_file.h"
#include "spacecurve/common/error.h"
#include "support/clearance_scene.h"
#include "support/scratch_dir.h"

namespace spacecurve::clearance {
namespace {
namespace fs = std::filesystem;

class OctreeFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("octree"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
  }
  fs::path dir_;
};

std::vector<std::array<double, 3>> sorted(const Points3& points) {
  std::vector<std::array<double, 3>> out;
  for (const auto& p : points) out.push_back({p.x(), p.y(), p.z()});
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(OctreeFile, BinaryRoundTripKeepsCellsAndAnswer) {
  Points3 scene = test::workpiecePoints(0.6);
  const Points3 box = test::boxPoints(test::BoxFixture{}, 0.6);
  scene.insert(scene.end(), box.begin(), box.end());
  const clearance::OccupancyOctree built = clearance::OccupancyOctree::fromPoints(scene, 0.75);
  {
    std::ofstream out(path("scene.bt"), std::ios::binary);
    writeOctreeBinary(built, out);
  }
  ASSERT_TRUE(isOctreeFile(path("scene.bt")));
  const clearance::OccupancyOctree read = readOctree(path("scene.bt"));
  EXPECT_EQ(read.resolution(), 0.75);
  EXPECT_EQ(read.source(), path("scene.bt"));
  const Points3 a = built.occupiedCellCentres(), b = read.occupiedCellCentres();
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(sorted(a), sorted(b));

  std::vector<poses::Pose> poses;
  for (int i = 0; i < 72; ++i) poses.push_back(test::circlePose(2 * M_PI * i / 72));
  clearance::ClearanceConfig config;
  config.tool_length = 40;
  const auto ra = clearance::checkClearance(poses, built, config),
             rb = clearance::checkClearance(poses, read, config);
  ASSERT_FALSE(ra.colliding.empty());
  ASSERT_EQ(ra.colliding.size(), rb.colliding.size());
  for (std::size_t k = 0; k < ra.colliding.size(); ++k) {
    EXPECT_EQ(ra.colliding[k].index, rb.colliding[k].index);
    EXPECT_EQ(ra.colliding[k].clearance, rb.colliding[k].clearance);
  }
}

TEST_F(OctreeFile, SceneFromPointFile) {
  write("scene.xyz", "0.5 0.5 0.5\n0.6 0.6 0.6\n3.5 0.5 0.5\n");
  const clearance::OccupancyOctree tree = readScene(path("scene.xyz"), 1.0);
  EXPECT_EQ(tree.sourcePoints(), 3u);
  const auto cells = sorted(tree.occupiedCellCentres());
  ASSERT_EQ(cells.size(), 2u);  // two points share the cell [0, 1)^3
  EXPECT_EQ(cells[0], (std::array<double, 3>{0.5, 0.5, 0.5}));
  EXPECT_EQ(cells[1], (std::array<double, 3>{3.5, 0.5, 0.5}));
}

TEST_F(OctreeFile, FullOtFileAndOtherTreeTypes) {
  octomap::OcTree tree(0.25);
  tree.updateNode(octomap::point3d(1.1f, 2.1f, 3.1f), true);    // one hit: probability 0.7, occupied
  tree.updateNode(octomap::point3d(-1.1f, 0.1f, 0.1f), false);  // one miss: free, not a cell of the scene
  ASSERT_TRUE(tree.write(path("scene.ot")));
  const clearance::OccupancyOctree read = readScene(path("scene.ot"), 99.0);  // the file's resolution wins
  EXPECT_EQ(read.resolution(), 0.25);
  const auto cells = sorted(read.occupiedCellCentres());
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells[0][0], 1.125, 1e-6);  // the centre of the 0.25 cell [1.0, 1.25)
  EXPECT_NEAR(cells[0][1], 2.125, 1e-6);
  EXPECT_NEAR(cells[0][2], 3.125, 1e-6);

  octomap::ColorOcTree color(0.25);
  color.updateNode(octomap::point3d(1, 2, 3), true);
  ASSERT_TRUE(color.write(path("color.ot")));
  try {
    readOctree(path("color.ot"));
    ADD_FAILURE() << "a ColorOcTree was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds an octree of type ColorOcTree; expected OcTree"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(OctreeFile, PointsOutsideTheOctreeAreADataErrorNamingTheFile) {
  write("far.xyz", "0 0 0\n1e9 0 0\n2 2 2\n");
  try {
    readScene(path("far.xyz"), 1.0);
    ADD_FAILURE() << "read";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path("far.xyz") + ": scene point 1 ", 0), 0u) << what;
  }
}

void expectInputError(const std::string& file, const std::string& needle) {
  try {
    readScene(file, 1.0);
    ADD_FAILURE() << file << " was read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_F(OctreeFile, BadFilesAreInputErrors) {
  expectInputError(path("missing.bt"), "no such file");
  expectInputError(path("missing.xyz"), "no such file");
  fs::create_directories(path("folder.bt"));
  expectInputError(path("folder.bt"), "is a directory");
  write("empty.bt", "");
  expectInputError(path("empty.bt"), "expected an OctoMap binary octree");
  std::string noise(4096, '\0');
  std::mt19937 rng(3);
  for (char& c : noise) c = static_cast<char>(rng() & 0xff);
  write("noise.bt", noise);
  expectInputError(path("noise.bt"), "expected an OctoMap binary octree");
  write("noise.ot", noise);
  expectInputError(path("noise.ot"), "expected an OctoMap octree");
  write("text.xyz", "1 2 3\n4 five 6\n");
  expectInputError(path("text.xyz"), "text.xyz:2");

  // A real .bt cut short.
  const clearance::OccupancyOctree tree =
      clearance::OccupancyOctree::fromPoints(test::workpiecePoints(1.0), 1.0);
  std::ostringstream whole;
  writeOctreeBinary(tree, whole);
  write("cut.bt", whole.str().substr(0, whole.str().size() / 2));
  expectInputError(path("cut.bt"), "expected an OctoMap binary octree");
}

}  // namespace
}  // namespace spacecurve::clearance
