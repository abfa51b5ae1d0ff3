// The command line as a user meets it: the sample planned, the JSON of fit-cylinder, options that must
// agree. The bad-input matrix is test_bad_input_matrix.cpp, determinism test_determinism.cpp.
#include <algorithm>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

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

// Table 1's noise (0.138 from the cylinder) over targets about 6 apart, and its sparse bends, may turn the
// tangent by 6.9-42 degrees:
// the warning names the worst intervals and the report holds each one's estimate; a wider limit names fewer,
// 89 degrees none, and the poses do not change.
TEST_F(Cli, TheTangentWarningAndTheReportAgreeAndFollowTheLimit) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  std::size_t previous = 0;
  std::string poses;
  for (const double limit : {89.0, 6.0, 3.0}) {
    const std::string name = "r" + std::to_string(static_cast<int>(limit)) + ".json";
    const CliRun run = runCli(dir_, "plan '" + sample + "' -o poses.csv --report " + name +
                                        " --max-tangent-error " + std::to_string(limit));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json adequacy = nlohmann::json::parse(readFile(dir_ / name)).at("adequacy");
    EXPECT_EQ(adequacy.at("max_tangent_error_deg").get<double>(), limit);
    std::size_t above = 0;
    for (const auto& segment : adequacy.at("segments")) {
      const double deg = segment.at("tangent_deg").get<double>();
      EXPECT_GT(deg, 0.0);
      EXPECT_EQ(segment.at("tangent_flagged").get<bool>(), deg > limit);
      above += deg > limit ? 1 : 0;
    }
    EXPECT_EQ(adequacy.at("tangent_flagged").get<std::size_t>(), above);
    EXPECT_GE(above, previous);
    previous = above;
    const std::string line = std::to_string(above) + " of 52 target intervals may have the tangent more than";
    EXPECT_EQ(run.err.find(line) != std::string::npos, above > 0) << run.err;
    if (poses.empty()) poses = readFile(dir_ / "poses.csv");
    EXPECT_EQ(readFile(dir_ / "poses.csv"), poses);
  }
  EXPECT_GT(previous, 0u);
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) rows.back().push_back(f);
  }
  return rows;
}

TEST_F(Cli, ExportsARobotProgramChosenByTheExtension) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  const CliRun run =
      runCli(dir_, "plan '" + sample +
                       "' -o path.src --speed 50 --accel 500 --approach 20 --retract 20 --tool-z inward");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  // 520 planned, the approach, the return onto the first pose (the curve is closed) and the retract.
  EXPECT_NE(run.err.find("523 krl poses -> path.src"), std::string::npos) << run.err;
  const std::string krl = readFile(dir_ / "path.src");
  EXPECT_EQ(krl.rfind("&ACCESS RVP\n&REL 1\nDEF path( )\n", 0), 0u) << krl.substr(0, 200);
  EXPECT_NE(krl.find("$VEL.CP = 0.050000 ; m/s\n"), std::string::npos);
  EXPECT_NE(krl.find("$ACC.CP = 0.500000 ; m/s^2\n"), std::string::npos);
  std::size_t moves = 0;  // a joint move onto the approach, a LIN onto the curve, a spline, a LIN out
  for (const char* move : {"\nPTP {X ", "\n  SPL {X ", "\nLIN {X "})
    for (std::size_t at = krl.find(move); at != std::string::npos; at = krl.find(move, at + 1)) ++moves;
  EXPECT_EQ(moves, 523u);
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"path.src"}));
  // --format wins over the extension.
  const CliRun ur =
      runCli(dir_, "plan '" + sample + "' -o prog.txt --format urscript --units mm --speed 100");
  ASSERT_EQ(ur.exit_code, 0) << ur.err;
  const std::string script = readFile(dir_ / "prog.txt");
  EXPECT_EQ(script.rfind("def prog():\n", 0), 0u);
  EXPECT_NE(script.find("a=1.2, v=0.100000, r=0.0001000)"), std::string::npos);
}

TEST_F(Cli, SpeedAddsATimeColumnAndApproachRowsKeepTheContract) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  const CliRun plain = runCli(dir_, "plan '" + sample + "'");
  // No orientation-rate limit here (0): the speed alone sets t (the limit: test_cli_programs.cpp).
  const CliRun timed =
      runCli(dir_, "plan '" + sample + "' --speed 40 --approach 15 --retract 10 --max-orientation-rate 0");
  ASSERT_EQ(timed.exit_code, 0) << timed.err;
  const auto a = csvRows(plain.out), b = csvRows(timed.out);
  ASSERT_EQ(b.size(), a.size() + 2);
  ASSERT_EQ(b[0].size(), 22u);
  EXPECT_EQ(b[0][20], "t");
  EXPECT_EQ(b[0][21], "kind");
  EXPECT_EQ(b[1][1], "-1");
  EXPECT_EQ(b[1][3], "-15");
  EXPECT_EQ(b[1][21], "approach");
  EXPECT_EQ(b.back()[21], "retract");
  for (std::size_t i = 1; i < a.size(); ++i) {  // the planned rows: the same contract columns, index + 1
    EXPECT_EQ(std::stoul(b[i + 1][0]), std::stoul(a[i][0]) + 1);
    EXPECT_TRUE(std::equal(a[i].begin() + 1, a[i].end(), b[i + 1].begin() + 1)) << i;
    EXPECT_EQ(b[i + 1][21], "path");
  }
  for (std::size_t i = 1; i + 1 < b.size(); ++i) {  // the requested speed between every pair of rows
    const double ds = std::stod(b[i + 1][3]) - std::stod(b[i][3]),
                 dt = std::stod(b[i + 1][20]) - std::stod(b[i][20]);
    EXPECT_NEAR(ds / dt, 40.0, 40.0 * 1e-9) << i;
  }
  // With --accel the mean speeds of neighbouring intervals change by at most the acceleration.
  const CliRun ramped = runCli(dir_, "plan '" + sample + "' --speed 40 --accel 100 --max-orientation-rate 0");
  ASSERT_EQ(ramped.exit_code, 0) << ramped.err;
  const auto c = csvRows(ramped.out);
  ASSERT_EQ(c[0].back(), "t");
  std::vector<double> v, tm;
  for (std::size_t i = 1; i + 1 < c.size(); ++i) {
    const double t0 = std::stod(c[i][20]), t1 = std::stod(c[i + 1][20]);
    v.push_back((std::stod(c[i + 1][3]) - std::stod(c[i][3])) / (t1 - t0));
    tm.push_back(0.5 * (t0 + t1));
    EXPECT_LE(v.back(), 40.0 * (1 + 1e-9));
  }
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    EXPECT_LE(std::abs(v[i + 1] - v[i]) / (tm[i + 1] - tm[i]), 100.0 * (1 + 1e-6)) << i;
  EXPECT_NEAR(v.front(), 0.5 * 100.0 * (std::stod(c[2][20])), 1e-9);  // the first interval starts from rest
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
  const CliRun smooth =
      runCli(dir_, "plan '" + sample + "' --smoothing 0.3 --step 2 --max-angle 5 --report r.json -o e.csv");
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
    targets << 120 * std::sin(t) * std::cos(p) << "," << 120 * std::sin(t) * std::sin(p) << ","
            << 120 * std::cos(t) << "\n";
  }
  targets.close();
  const CliRun run = runCli(
      dir_, "plan targets.csv --surface-cloud scan.pcd --project-to-surface -o poses.csv --report r.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string report = readFile(dir_ / "r.json");
  EXPECT_NE(report.find("\"normal\": \"surface\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"max_projection\""), std::string::npos);
  const CliRun forced =
      runCli(dir_, "plan targets.csv --surface-cloud scan.pcd --normal cylinder -o p2.csv --report r2.json");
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

// Issue 14: two seams on one pipe (radius 50), 40 and 30 targets at random positions on arcs of 0-120
// degrees at heights 0 and 30 (uniform spacings above a 1.2 mm floor, so that none merge as duplicates):
// each arc's largest gap is at most 10 mm, the seams 30 mm apart, at least 3 times that, and no end of one
// continues into the other. Exit 4, the count and the sizes; --largest-curve plans the larger; --max-gap
// above the separation joins them.
TEST_F(Cli, TwoSeamsOnOnePipeAreSeparateCurves) {
  std::mt19937_64 rng(7);
  std::string text;
  double largest_gap = 0.0;
  for (const auto& [count, height] : {std::pair<int, double>{40, 0.0}, {30, 30.0}}) {
    std::vector<double> angles;
    while (angles.size() < static_cast<std::size_t>(count)) {
      angles.clear();
      const double arc = 50.0 * 2.0 * M_PI / 3.0, floor = 1.2;
      for (int i = 0; i < count; ++i)
        angles.push_back((arc - count * floor) * static_cast<double>(rng() >> 11) / 9007199254740992.0);
      std::sort(angles.begin(), angles.end());
      for (int i = 0; i < count; ++i)
        angles[static_cast<std::size_t>(i)] = (angles[static_cast<std::size_t>(i)] + i * floor) / 50.0;
      double gap = 0.0;
      for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
      if (gap * 50.0 > 10.0)
        angles.clear();  // keep the seams at least 3 of their own largest gaps apart
      else
        largest_gap = std::max(largest_gap, gap * 50.0);
    }
    for (const double a : angles)
      text += std::to_string(50.0 * std::cos(a)) + " " + std::to_string(50.0 * std::sin(a)) + " " +
              std::to_string(height) + "\n";
  }
  ASSERT_LE(3.0 * largest_gap, 30.0);
  writeFile(dir_ / "seams.xyz", text);
  const CliRun run = runCli(dir_, "plan seams.xyz -o poses.csv");
  EXPECT_EQ(run.exit_code, 4) << run.err;
  EXPECT_NE(run.err.find("2 separate curves (sizes 40, 30)"), std::string::npos) << run.err;
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"seams.xyz"}));
  const CliRun larger = runCli(dir_, "plan seams.xyz -o poses.csv --largest-curve --report r.json");
  ASSERT_EQ(larger.exit_code, 0) << larger.err;
  EXPECT_NE(readFile(dir_ / "r.json").find("\"curves_found\": [\n    40,\n    30\n  ]"), std::string::npos);
  EXPECT_NE(larger.err.find("30 target(s) of 1 smaller curve(s) dropped"), std::string::npos) << larger.err;
  const CliRun joined = runCli(dir_, "plan seams.xyz -o poses.csv --max-gap 100");
  EXPECT_EQ(joined.exit_code, 0) << joined.err;
}

// A seam of 35 degrees on a cylinder of radius 80, waving 5 up and down: the radius is past the targets'
// extent (the bounding box's diagonal, 49), which the targets of one short curve may determine poorly. The
// plan warns and the report says so;
// --radius-max below it keeps the old error.
TEST_F(Cli, AShortSeamsCylinderPastTheTargetsExtentIsWarnedOf) {
  std::string text;
  const double arc = 35.0 * M_PI / 180.0;
  for (int i = 0; i < 80; ++i) {
    const double a = arc * (i + 0.3 * std::sin(7.3 * i)) / 79.0;  // uneven spacing
    const double z = 5.0 * std::sin(2.0 * M_PI * a / arc) + 0.02 * std::sin(13.7 * i);
    text += std::to_string(80.0 * std::cos(a)) + " " + std::to_string(80.0 * std::sin(a)) + " " +
            std::to_string(z) + "\n";
  }
  writeFile(dir_ / "seam.xyz", text);
  const CliRun run = runCli(dir_, "plan seam.xyz -o poses.csv --report r.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("warning: the cylinder's radius"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("is past the targets' extent"), std::string::npos) << run.err;
  const nlohmann::json cylinder = nlohmann::json::parse(readFile(dir_ / "r.json")).at("cylinder");
  EXPECT_TRUE(cylinder.at("wide_radius").get<bool>());
  EXPECT_NEAR(cylinder.at("radius").get<double>(), 80.0, 1.0);  // this wave determines it
  const CliRun limited = runCli(dir_, "plan seam.xyz -o limited.csv --radius-max 40");
  EXPECT_NE(limited.exit_code, 0);
  EXPECT_NE(limited.err.find("no cylinder found"), std::string::npos) << limited.err;
  EXPECT_EQ(entries(dir_),
            (std::set<std::string>{"seam.xyz", "poses.csv", "r.json"}));  // nothing half-written
  const CliRun table1 =
      runCli(dir_, "plan '" + std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv' -o t.csv");
  EXPECT_EQ(table1.err.find("past the targets' extent"), std::string::npos) << table1.err;
}

}  // namespace
}  // namespace spacecurve::test
