// `fit-cylinder --viewpoint` (issue 19) as a user meets it: an open cup, its outer wall (r 42) and, through
// its opening, the inside of its far wall (r 39: a 3 mm wall, within the inlier threshold of the noise, 0.8),
// as a camera at the origin sees them, written as an organized PCD (a range image: `auto` takes the origin as
// the viewpoint) and as an unorganized one (`auto` has none). The truth is the scene's own radii; a bad value
// is one line, exit 2, nothing written.
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"

namespace spacecurve::test {
namespace {

// The cup stands on a table 600 in front of and 350 below the camera; `height` rows of the PCD.
void writeCup(const fs::path& file, int height) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.8);
  const Eigen::Vector3d base(0, 600, -350);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8000; ++i) {  // the outer wall's side facing the camera (-y)
    const double t = M_PI * (1.05 + 0.9 * u(rng)), h = 100 * u(rng);
    p.push_back(base + Eigen::Vector3d(42 * std::cos(t), 42 * std::sin(t), h));
  }
  for (int i = 0; i < 5000; ++i) {  // the inside of the far wall, its upper part seen over the rim
    const double t = M_PI * u(rng), h = 100 * (0.35 + 0.65 * u(rng));
    p.push_back(base + Eigen::Vector3d(39 * std::cos(t), 39 * std::sin(t), h));
  }
  for (int i = 0; i < 7000; ++i)
    p.push_back(base + Eigen::Vector3d(-200 + 400 * u(rng), -200 + 400 * u(rng), 0));
  for (auto& x : p) x += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  std::ofstream out(file);
  out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
      << p.size() / static_cast<std::size_t>(height) << "\nHEIGHT " << height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << p.size() << "\nDATA ascii\n";
  for (const auto& x : p) out << x.x() << " " << x.y() << " " << x.z() << "\n";
}

double radius(const CliRun& run) { return nlohmann::json::parse(run.out).at("radius").get<double>(); }

TEST_F(Cli, FitCylinderSeesACupFromItsViewpoint) {
  writeCup(dir_ / "image.pcd", 2);
  writeCup(dir_ / "flat.pcd", 1);
  const CliRun image = runCli(dir_, "fit-cylinder image.pcd --radius-max 100 --json");
  ASSERT_EQ(image.exit_code, 0) << image.err;
  EXPECT_NEAR(radius(image), 42.0, 0.5);  // auto: the organized cloud's origin
  EXPECT_EQ(nlohmann::json::parse(image.out).at("viewpoint"), nlohmann::json::parse("[0.0, 0.0, 0.0]"));
  // Its inliers (points 0-7999 are the outer wall, 8000-12999 the inside): the wall's, none of the inside.
  ASSERT_EQ(runCli(dir_, "fit-cylinder image.pcd --radius-max 100 -o in.csv --write indices").exit_code, 0);
  std::ifstream in(dir_ / "in.csv");
  std::size_t wall = 0, inside = 0;
  std::string line;
  std::getline(in, line);  // index,cylinder
  while (std::getline(in, line)) {
    const std::size_t i = std::stoul(line.substr(0, line.find(',')));
    wall += i < 8000;
    inside += i >= 8000 && i < 13000;
  }
  EXPECT_GE(wall, 7000u);
  EXPECT_EQ(inside, 0u);
  const CliRun blind = runCli(dir_, "fit-cylinder image.pcd --radius-max 100 --viewpoint none --json");
  ASSERT_EQ(blind.exit_code, 0) << blind.err;
  EXPECT_TRUE(nlohmann::json::parse(blind.out).at("viewpoint").is_null());
  EXPECT_GT(std::abs(radius(blind) - 42.0), 0.5);  // without it: the wall and the inside in one fit
  // auto on an unorganized cloud whose VIEWPOINT is the default: no viewpoint, as `none`.
  const CliRun flat = runCli(dir_, "fit-cylinder flat.pcd --radius-max 100 --json");
  ASSERT_EQ(flat.exit_code, 0) << flat.err;
  EXPECT_NEAR(radius(flat), radius(blind), 1e-9);
  const CliRun given = runCli(dir_, "fit-cylinder flat.pcd --radius-max 100 --viewpoint 0,0,0 --json");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_NEAR(radius(given), 42.0, 0.5);

  const auto before = entries(dir_);
  const CliRun bad = runCli(dir_, "fit-cylinder image.pcd --viewpoint 0,0 -o bad.json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(linesBesidesWarnings(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("--viewpoint"), std::string::npos) << bad.err;
  EXPECT_EQ(entries(dir_), before);
  // Checked before the input is read: a missing input is not what it reports.
  const CliRun early = runCli(dir_, "fit-cylinder missing.pcd --viewpoint 1,x,2");
  EXPECT_EQ(early.exit_code, 2) << early.err;
  EXPECT_NE(early.err.find("--viewpoint"), std::string::npos) << early.err;
}

}  // namespace
}  // namespace spacecurve::test
