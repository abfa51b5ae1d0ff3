// The command line as a user meets it: the sample planned, the JSON of fit-cylinder, options that must
// agree. The bad-input matrix is test_bad_input_matrix.cpp, determinism test_determinism.cpp.
#include <cmath>
#include <random>

#include "cli/cli_run.h"

namespace spacecurve::test {
namespace {

TEST_F(Cli, PlansTheSampleAndSaysWhereTheOutputsWent) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  const std::string before = readFile(sample);
  const CliRun run = runCli(dir_, "plan '" + sample + "' --method paper -o poses.csv --report report.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("520 poses -> poses.csv; report -> report.json"), std::string::npos) << run.err;
  const std::string csv = readFile(dir_ / "poses.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 521);
  EXPECT_EQ(csv.rfind("index,segment,u,s,x,y,z,kx,ky,kz,mx,my,mz,bx,by,bz,qw,qx,qy,qz\n", 0), 0u);
  EXPECT_NE(readFile(dir_ / "report.json").find("\"poses\": 520"), std::string::npos);
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"poses.csv", "report.json"}));
  EXPECT_EQ(readFile(sample), before);
  // Without -o the poses go to standard output, the same bytes.
  const CliRun to_stdout = runCli(dir_, "plan '" + sample + "' --method paper");
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, csv);
}

TEST_F(Cli, FitCylinderPrintsTheDesignJson) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  const CliRun run = runCli(dir_, "fit-cylinder '" + sample + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* key : {"\"axis_point\"", "\"axis_direction\"", "\"radius\"", "\"inliers\": 61", "\"rms\""})
    EXPECT_NE(run.out.find(key), std::string::npos) << key << "\n" << run.out;
  EXPECT_EQ(run.out.front(), '{');
}

TEST_F(Cli, AngleOrderingGivesTheSamePosesOnTable1AndThreadsDoNotMatter) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  ASSERT_EQ(runCli(dir_, "plan '" + sample + "' -o a.csv").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "plan '" + sample + "' --order angle -o b.csv").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "plan '" + sample + "' --threads 1 -o c.csv").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "plan '" + sample + "' --threads 2 --seed 1 -o d.csv").exit_code, 0);
  EXPECT_EQ(readFile(dir_ / "a.csv"), readFile(dir_ / "b.csv"));
  EXPECT_EQ(readFile(dir_ / "c.csv"), readFile(dir_ / "d.csv"));
  EXPECT_EQ(readFile(dir_ / "a.csv"), readFile(dir_ / "c.csv"));
  const CliRun smooth = runCli(dir_, "plan '" + sample + "' --smoothing 0.3 --step 2 --max-angle 5 --report r.json -o e.csv");
  ASSERT_EQ(smooth.exit_code, 0) << smooth.err;
  EXPECT_NE(readFile(dir_ / "r.json").find("\"max_angle_deg\": 5"), std::string::npos);
}

TEST_F(Cli, PlansWithNormalsFromASurfaceScan) {
  // A sphere-cap scan (R = 120) as an ASCII PCD whose VIEWPOINT is above it, and 40 targets on it.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  std::ofstream scan(dir_ / "scan.pcd");
  const int n = 30000;
  scan << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << n
       << "\nHEIGHT 1\nVIEWPOINT 0 0 500 1 0 0 0\nPOINTS " << n << "\nDATA ascii\n";
  const double cos_max = std::cos(50 * M_PI / 180);
  for (int i = 0; i < n; ++i) {
    const double c = cos_max + (1 - cos_max) * unit(rng), a = 2 * M_PI * unit(rng), s = std::sqrt(1 - c * c);
    scan << 120 * s * std::cos(a) << " " << 120 * s * std::sin(a) << " " << 120 * c << "\n";
  }
  scan.close();
  std::ofstream targets(dir_ / "targets.csv");
  targets << "x,y,z\n";
  for (int i = 0; i < 40; ++i) {
    const double p = 2 * M_PI * i / 40, t = (30 + 6 * std::sin(3 * p)) * M_PI / 180;
    targets << 120 * std::sin(t) * std::cos(p) << "," << 120 * std::sin(t) * std::sin(p) << "," << 120 * std::cos(t) << "\n";
  }
  targets.close();
  const CliRun run = runCli(dir_, "plan targets.csv --surface-cloud scan.pcd --project-to-surface -o poses.csv --report r.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string report = readFile(dir_ / "r.json");
  EXPECT_NE(report.find("\"normal\": \"surface\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"max_projection\""), std::string::npos);
  const CliRun forced = runCli(dir_, "plan targets.csv --surface-cloud scan.pcd --normal cylinder -o p2.csv --report r2.json");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(readFile(dir_ / "r2.json").find("surface_cloud_ignored"), std::string::npos);
}

TEST_F(Cli, HelpHasAnExample) {
  const CliRun run = runCli(dir_, "plan --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("spacecurve plan samples/seed_table1.tsv"), std::string::npos) << run.out;
  const CliRun none = runCli(dir_, "");
  EXPECT_EQ(none.exit_code, 2);
}

}  // namespace
}  // namespace spacecurve::test
