// The command line as a user meets it: exit codes, one-line errors, nothing half-written, inputs untouched.
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

namespace {
namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int exit_code;
  std::string out, err;
};

// Runs `spacecurve ARGS` in `dir`; stdout and stderr go to files outside it.
CliRun runCli(const fs::path& dir, const std::string& args) {
  const fs::path out = dir.parent_path() / (dir.filename().string() + ".stdout");
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string command =
      "cd '" + dir.string() + "' && '" SPACECURVE_CLI "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), readFile(out), readFile(err)};
  fs::remove(out);
  fs::remove(err);
  return run;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(e.path().lexically_relative(dir).string());
  return names;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("spacecurve_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

struct BadInput {
  const char* name;
  std::string content;  // written to in.csv; "<missing>" writes nothing, "<dir>" makes a folder
  std::string args;     // after "plan"
  int exit_code;
  std::string message;
};

std::string garbage() {
  std::string bytes(512, '\0');
  std::mt19937 rng(4);
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  return bytes;
}

const std::vector<BadInput>& badInputs() {
  static const std::vector<BadInput> cases = {
      {"missing file", "<missing>", "in.csv -o out.csv --report r.json", 3, "in.csv: no such file"},
      {"directory", "<dir>", "in.csv -o out.csv --report r.json", 3, "is a directory"},
      {"empty file", "", "in.csv -o out.csv --report r.json", 3, "in.csv: file is empty"},
      {"header only", "x,y,z\n", "in.csv -o out.csv --report r.json", 3, "header only"},
      {"non-numeric field", "x,y,z\n1,2,3\n4,x5,6\n", "in.csv -o out.csv --report r.json", 3,
       "in.csv:3:3: 'x5' is not a number"},
      {"row with 2 columns", "1,2,3\n4,5\n", "in.csv -o out.csv --report r.json", 3,
       "in.csv:2:1: found 2 fields; expected 3"},
      {"NaN", "1,2,3\n1,nan,3\n", "in.csv -o out.csv --report r.json", 3, "in.csv:2:3: 'nan' is not finite"},
      {"Inf", "1,2,3\n1,2,Inf\n", "in.csv -o out.csv --report r.json", 3, "in.csv:2:5: 'Inf' is not finite"},
      {"binary garbage", garbage(), "in.csv -o out.csv --report r.json", 3, "binary data in a text file"},
      {"fewer than 4 targets", "10,0,0\n10.001,0,0\n0,10,0\n-10,0,0\n-10,0.001,0\n",
       "in.csv --method paper -o out.csv --report r.json", 4, "fewer than 4 distinct targets"},
      {"robust: fewer than 6 points", "10,0,0\n0,10,0\n-10,0,0\n0,-10,0\n7,7,1\n", "in.csv -o out.csv", 4,
       "a cylinder needs at least 6 points, got 5"},
      {"fit-cylinder: collinear", "0,0,0\n1,1,1\n2,2,2\n3,3,3\n4,4,4\n5,5,5\n6,6,6\n", "<fit> in.csv --json", 7,
       "collinear"},
      {"fit-cylinder: flat, no circle", "0,0,0\n1,0,0\n2,0,0\n0,1,0\n1,1,0\n2,1,0\n0,2,0\n1,2,0\n2,2,0\n5,5,0\n",
       "<fit> in.csv -o fit.json", 7, "on one plane but on no circle"},
      {"fit-cylinder: radius range excludes all", "", "<fit> in.csv --radius-min 500 --radius-max 600 -o fit.json", 8,
       "no cylinder found"},
      {"fit-cylinder: radius-max below radius-min", "1,0,0\n", "<fit> in.csv --radius-min 5 --radius-max 1", 2,
       "below radius-min"},
      {"output folder missing", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o nope/out.csv", 5,
       "folder 'nope' does not exist"},
      {"report folder missing", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --report nope/r.json", 5,
       "does not exist"},
      {"report is the output", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --report ./out.csv", 5,
       "--report is the same file as --output"},
      {"output is the input", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o ./in.csv", 5, "is the input file"},
      {"unknown option", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --bogus", 2, "bogus"},
      {"subdivisions out of range", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --subdivisions 0", 2,
       "subdivisions"},
      {"unknown extension", "1,0,0\n", "in.dat -o out.csv", 3, "unknown extension '.dat'"},
      {"unknown pose format", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.src --format kuka", 2,
       "--format: unknown format 'kuka'; expected csv, json, pcd, ply, krl, rapid or urscript"},
      {"format without -o", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv --format krl", 2, "--format: needs -o FILE"},
      {"unknown output extension", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.txt", 2,
       "out.txt: unknown extension '.txt' for poses"},
      {"speed 0", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.src --speed 0", 2,
       "--speed: 0 is not a speed; expected a number > 0"},
      {"speed negative", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --speed -5", 2,
       "--speed: -5 is not a speed; expected a number > 0"},
      {"speed 0 to stdout", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv --speed 0", 2, "--speed: 0 is not a speed"},
      {"accel 0", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.mod --speed 10 --accel 0", 2,
       "--accel: 0 is not an acceleration; expected a number > 0"},
      {"accel negative", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.script --speed 10 --accel -2", 2,
       "--accel: -2 is not an acceleration"},
      {"accel without speed", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --accel 5", 2,
       "--accel: needs --speed"},
      {"unknown units", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.src --units cm", 2,
       "--units: unknown unit 'cm'; expected mm or m"},
      {"unknown tool-z", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.src --tool-z down", 2,
       "--tool-z: unknown direction 'down'; expected inward or outward"},
      {"tool-z on the CSV", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.csv --tool-z inward", 2,
       "--tool-z: a csv file keeps the paper's frame"},
      {"speed on a PLY", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.ply --speed 5", 2, "carries no times"},
      {"negative approach", "1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n", "in.csv -o out.src --approach -3", 2,
       "--approach: -3 is not a distance"},
  };
  return cases;
}

TEST_F(Cli, BadInputGivesOneLineANonZeroExitAndLeavesNothing) {
  for (const BadInput& c : badInputs()) {
    SCOPED_TRACE(c.name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string file = c.args.find("in.dat") != std::string::npos ? "in.dat" : "in.csv";
    if (std::string(c.name) == "fit-cylinder: radius range excludes all") {
      std::ofstream wave(dir_ / file);  // a good cylinder of radius 45 that the limits exclude
      for (int i = 0; i < 60; ++i)
        wave << 45 * std::cos(i * 0.1047) << "," << 45 * std::sin(i * 0.1047) << "," << 20 * std::sin(3 * i * 0.1047) << "\n";
    } else if (c.content == "<dir>") {
      fs::create_directories(dir_ / file);
    } else if (c.content != "<missing>") {
      std::ofstream(dir_ / file, std::ios::binary) << c.content;
    }
    const auto before = entries(dir_);
    const std::string content_before = fs::is_regular_file(dir_ / file) ? readFile(dir_ / file) : "";
    const bool fit = c.args.rfind("<fit> ", 0) == 0;
    const CliRun run = runCli(dir_, fit ? "fit-cylinder " + c.args.substr(6) : "plan " + c.args);
    EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_EQ(run.err.rfind("spacecurve: error: ", 0), 0u) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(entries(dir_), before);  // no output, no temporary file
    if (fs::is_regular_file(dir_ / file)) {
      EXPECT_EQ(readFile(dir_ / file), content_before);
    }
  }
}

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
  const CliRun run = runCli(dir_, "plan '" + sample +
                                      "' -o path.src --speed 50 --accel 500 --approach 20 --retract 20 --tool-z inward");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find("522 krl poses -> path.src"), std::string::npos) << run.err;
  const std::string krl = readFile(dir_ / "path.src");
  EXPECT_EQ(krl.rfind("&ACCESS RVP\n&REL 1\nDEF path( )\n", 0), 0u) << krl.substr(0, 200);
  EXPECT_NE(krl.find("$VEL.CP = 0.050000 ; m/s\n"), std::string::npos);
  EXPECT_NE(krl.find("$ACC.CP = 0.500000 ; m/s^2\n"), std::string::npos);
  std::size_t lin = 0;
  for (std::size_t at = krl.find("\nLIN {X "); at != std::string::npos; at = krl.find("\nLIN {X ", at + 1)) ++lin;
  EXPECT_EQ(lin, 522u);
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"path.src"}));
  // --format wins over the extension.
  const CliRun ur = runCli(dir_, "plan '" + sample + "' -o prog.txt --format urscript --units mm --speed 100");
  ASSERT_EQ(ur.exit_code, 0) << ur.err;
  const std::string script = readFile(dir_ / "prog.txt");
  EXPECT_EQ(script.rfind("def prog():\n", 0), 0u);
  EXPECT_NE(script.find("a=1.2, v=0.100000, r=0.0001000)"), std::string::npos);
}

TEST_F(Cli, SpeedAddsATimeColumnAndApproachRowsKeepTheContract) {
  const std::string sample = std::string(SPACECURVE_SAMPLES_DIR) + "/seed_table1.tsv";
  const CliRun plain = runCli(dir_, "plan '" + sample + "'");
  const CliRun timed = runCli(dir_, "plan '" + sample + "' --speed 40 --approach 15 --retract 10");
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
    const double ds = std::stod(b[i + 1][3]) - std::stod(b[i][3]), dt = std::stod(b[i + 1][20]) - std::stod(b[i][20]);
    EXPECT_NEAR(ds / dt, 40.0, 40.0 * 1e-9) << i;
  }
  // With --accel the mean speeds of neighbouring intervals change by at most the acceleration.
  const CliRun ramped = runCli(dir_, "plan '" + sample + "' --speed 40 --accel 100");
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
  for (std::size_t i = 0; i + 1 < v.size(); ++i) EXPECT_LE(std::abs(v[i + 1] - v[i]) / (tm[i + 1] - tm[i]), 100.0 * (1 + 1e-6)) << i;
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
