// `plan --scene`: the colliding poses of the cylinder-plus-box scene, the same answer from the .bt that
// --octomap-out wrote, and bad scenes or tool sizes as one-line errors with nothing written.
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "support/clearance_scene.h"
#include "support/scratch_dir.h"

namespace {
using spacecurve::test::CliRun;
using spacecurve::test::entries;
using spacecurve::test::readFile;
using spacecurve::test::runCli;
namespace fs = std::filesystem;

class ClearanceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = spacecurve::test::scratchDir("clearance");
    std::ofstream targets(dir_ / "targets.csv");  // 36 targets, every 10 degrees on the circle z = 50
    targets << "x,y,z\n";
    for (int i = 0; i < 36; ++i)
      targets << 50 * std::cos(i * M_PI / 18) << "," << 50 * std::sin(i * M_PI / 18) << ",50\n";
    std::ofstream scene(dir_ / "scene.xyz");
    scene.precision(10);
    for (const auto* part : {&workpiece_, &box_})
      for (const auto& p : *part) scene << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  spacecurve::Points3 workpiece_ = spacecurve::test::workpiecePoints(0.5);
  spacecurve::Points3 box_ = spacecurve::test::boxPoints(spacecurve::test::BoxFixture{}, 0.5);
};

// Row i of the pose CSV: position and b.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> readPoses(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("index,segment,u,s,x,y,z,kx,ky,kz,mx,my,mz,bx,by,bz", 0), 0u);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> poses;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream s(line);
    for (std::string item; std::getline(s, item, ',');) f.push_back(std::stod(item));
    poses.push_back({{f[4], f[5], f[6]}, {f[13], f[14], f[15]}});
  }
  return poses;
}

std::vector<std::size_t> collidingIndices(const nlohmann::json& report) {
  std::vector<std::size_t> out;
  for (const auto& p : report.at("clearance").at("colliding_poses"))
    out.push_back(p.at("index").get<std::size_t>());
  return out;
}

constexpr const char* kTool = "--tool-radius 5 --tool-length 40";

TEST_F(ClearanceCli, ReportsExactlyThePosesThatMeetTheBoxAndTheBtGivesTheSame) {
  const CliRun first = runCli(
      dir_, std::string("plan targets.csv --method paper --subdivisions 2 -o poses.csv --report r1.json "
                        "--scene scene.xyz --resolution 1 ") +
                kTool + " --octomap-out scene.bt");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("clearance: 8 of 72 poses collide"), std::string::npos) << first.err;
  ASSERT_TRUE(fs::exists(dir_ / "scene.bt"));
  EXPECT_EQ(readFile(dir_ / "scene.bt").rfind("# Octomap OcTree binary file", 0), 0u);

  // Ground truth from the written poses and the box alone.
  const auto poses = readPoses(dir_ / "poses.csv");
  ASSERT_EQ(poses.size(), 72u);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& [p, b] = poses[i];
    ASSERT_NEAR(p.z(), 50, 1e-9);
    ASSERT_NEAR(b.z(), 0, 1e-9);
    const double gap = spacecurve::test::separation(spacecurve::test::toolRectangle(p, b, 40, 5),
                                                    spacecurve::test::boxRectangle({}));
    ASSERT_GT(std::abs(gap), 1.5) << "pose " << i << " is too close to call";
    if (gap < 0) expected.push_back(i);
  }
  ASSERT_EQ(expected.size(), 8u);
  const nlohmann::json r1 = nlohmann::json::parse(readFile(dir_ / "r1.json"));
  EXPECT_EQ(collidingIndices(r1), expected);
  EXPECT_EQ(r1["clearance"]["checked_poses"], 72);
  EXPECT_EQ(r1["clearance"]["scene_points"], workpiece_.size() + box_.size());

  // The octree written, read back as the scene, without --resolution: the same answer.
  const CliRun second =
      runCli(dir_, std::string("plan targets.csv --method paper --subdivisions 2 -o poses2.csv --report "
                               "r2.json --scene scene.bt ") +
                       kTool);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json r2 = nlohmann::json::parse(readFile(dir_ / "r2.json"));
  EXPECT_EQ(r2["clearance"]["colliding_poses"], r1["clearance"]["colliding_poses"]);
  EXPECT_EQ(r2["clearance"]["occupied_cells"], r1["clearance"]["occupied_cells"]);
  EXPECT_EQ(r2["clearance"]["resolution"], 1.0);
  EXPECT_EQ(readFile(dir_ / "poses2.csv"), readFile(dir_ / "poses.csv"));

  // The octree's resolution is its own: a different --resolution is an error.
  const CliRun clash =
      runCli(dir_, std::string("plan targets.csv --method paper --scene scene.bt --resolution 2 ") + kTool);
  EXPECT_EQ(clash.exit_code, 2) << clash.err;
  EXPECT_NE(clash.err.find("--resolution 2: scene.bt has cells of 1"), std::string::npos) << clash.err;
}

TEST_F(ClearanceCli, CsvOnStdoutStaysCleanWithOctomapOut) {
  const CliRun r =
      runCli(dir_, std::string("plan targets.csv --method paper --subdivisions 2 --scene scene.xyz ") +
                       kTool + " --octomap-out scene.bt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("index,segment,", 0), 0u);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 73);  // header + 72 poses, no OctoMap chatter
}

TEST_F(ClearanceCli, BadScenesAndToolsAreOneLineErrorsAndWriteNothing) {
  std::ofstream(dir_ / "noise.bt", std::ios::binary) << std::string(300, '\x7f') << "garbage";
  std::ofstream(dir_ / "broken.xyz") << "1 2 3\n4 five 6\n";
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  } cases[] = {
      {"--scene missing.xyz", 3, "missing.xyz: no such file"},
      {"--scene missing.bt", 3, "missing.bt: no such file"},
      {"--scene noise.bt", 3, "noise.bt: "},
      {"--scene broken.xyz", 3, "broken.xyz:2"},
      {"--scene scene.xyz --resolution 0", 2,
       "--resolution: '0' is out of range; expected a number in (0, 1e+12]"},
      {"--scene scene.xyz --resolution -1", 2, "--resolution: '-1' is out of range"},
      {"--scene scene.xyz --tool-radius 0", 2, "--tool-radius: '0' is out of range"},
      {"--scene scene.xyz --tool-radius -2", 2, "--tool-radius: '-2' is out of range"},
      {"--scene scene.xyz --tool-length 0", 2, "--tool-length: '0' is out of range"},
      {"--scene scene.xyz --contact-clearance -1", 2, "--contact-clearance: '-1' is out of range"},
      {"--octomap-out scene.bt", 2, "--scene"},
      {"--scene scene.xyz --octomap-out scene.xyz", 5, "scene.xyz"},
      {"--scene scene.xyz --octomap-out r.json", 5, "--octomap-out is the same file as another output"},
  };
  const std::string scene_before = readFile(dir_ / "scene.xyz");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto before = entries(dir_);
    const std::string out = c.args.find("--octomap-out") == std::string::npos ? " --octomap-out out.bt" : "";
    const CliRun r =
        runCli(dir_, "plan targets.csv --method paper -o poses.csv --report r.json " + c.args + out);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("spacecurve: ", 0), 0u) << r.err;
    EXPECT_EQ(entries(dir_), before);  // no poses.csv, r.json, out.bt or temporary file
  }
  EXPECT_EQ(readFile(dir_ / "scene.xyz"), scene_before);
}

}  // namespace

// Approach and retract moves are checked too, and the reported indices are the CSV's rows (74 of them).
TEST_F(ClearanceCli, ApproachAndRetractMovesAreCheckedAsCsvRows) {
  const CliRun r = runCli(
      dir_, std::string("plan targets.csv --method paper --subdivisions 2 -o poses.csv --report r.json "
                        "--scene scene.xyz --resolution 1 --approach 10 --retract 10 ") +
                kTool);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir_ / "poses.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::size_t> expected;
  std::size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    std::vector<double> f;
    std::stringstream s(line);
    for (std::string item; f.size() < 16 && std::getline(s, item, ',');) f.push_back(std::stod(item));
    const Eigen::Vector3d p(f[4], f[5], f[6]), b(f[13], f[14], f[15]);
    const double gap = spacecurve::test::separation(spacecurve::test::toolRectangle(p, b, 40, 5),
                                                    spacecurve::test::boxRectangle({}));
    ASSERT_GT(std::abs(gap), 1.5) << "row " << rows << " is too close to call";
    if (gap < 0) expected.push_back(rows);
  }
  ASSERT_EQ(rows, 74u);
  const nlohmann::json report = nlohmann::json::parse(readFile(dir_ / "r.json"));
  EXPECT_EQ(report["clearance"]["checked_poses"], 74);
  EXPECT_EQ(collidingIndices(report), expected);
}

// A tool far longer than the scene, or far thinner than its cells, costs no more than a bounded cover.
TEST_F(ClearanceCli, HugeOrThinToolsFinish) {
  for (const char* tool : {"--tool-radius 5 --tool-length 1e12", "--tool-radius 1e-6 --tool-length 40"}) {
    const CliRun r = runCli(
        dir_, std::string("plan targets.csv --method paper --subdivisions 2 -o poses.csv --report r.json "
                          "--scene scene.xyz --resolution 1 ") +
                  tool);
    ASSERT_EQ(r.exit_code, 0) << tool << ": " << r.err;
    const nlohmann::json report = nlohmann::json::parse(readFile(dir_ / "r.json"));
    EXPECT_EQ(report["clearance"]["checked_poses"], 72) << tool;
  }
}
