// `spacecurve render` and `plan --png` as a user runs them: the PNG of Table 1's path, decoded here with
// libpng (not VTK), has the requested size, a dominant background, and the curve, target and frame colours
// in sensible amounts; views change the picture; bad input writes nothing.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <png.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "support/scratch_dir.h"

namespace {
namespace fs = std::filesystem;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// An independent reader: libpng's simplified API, decoded to 8-bit RGB.
Image readPng(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("not a PNG: " + path.string());
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr))
    throw std::runtime_error("bad PNG data");
  return image;
}

// The colours documented in README "Pictures" (render_config.h), typed in here again.
constexpr std::array<int, 3> kWhite{255, 255, 255}, kCurve{40, 40, 40}, kTarget{255, 140, 0}, kRed{230, 0, 0},
    kGreen{0, 170, 0}, kBlue{0, 0, 230};

double distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// Pixels within 60 (of 441) of `colour`: the line centres; anti-aliased edges blend towards white.
std::size_t count(const Image& image, const std::array<int, 3>& colour, double tolerance = 60.0) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += distance(image.at(x, y), colour) <= tolerance ? 1 : 0;
  return n;
}

struct CliRun {
  int exit_code;
  std::string err;
};

CliRun run(const fs::path& dir, const std::string& args, const std::string& environment = "") {
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string command = "cd '" + dir.string() + "' && " + environment + " '" SPACECURVE_CLI "' " +
                              args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

class RenderPng : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = spacecurve::test::scratchDir("render");
    fs::copy_file(SPACECURVE_SAMPLES_DIR "/seed_table1.tsv", dir_ / "table1.tsv");
  }
  void TearDown() override { fs::remove_all(dir_); }
  Image render(const std::string& name, const std::string& options) {
    const CliRun r = run(dir_, "render table1.tsv -o " + name + " " + options);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return readPng(dir_ / name);
  }
  fs::path dir_;
};

TEST_F(RenderPng, Table1PathShowsCurveTargetsAndFrames) {
  const Image image = render("t1.png", "--width 640 --height 480");
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  const double pixels = 640.0 * 480.0;
  const double white = static_cast<double>(count(image, kWhite, 10.0)) / pixels;
  std::cout << "background: " << 100.0 * white << " % of the pixels\n";
  EXPECT_GT(white, 0.80) << "the background dominates";
  EXPECT_LT(white, 0.995) << "something is drawn";
  // 520 poses, 58 frames (every 9th), 52 targets + the outlier + the duplicates: each in sensible amounts.
  for (const auto& [name, colour, low, high] :
       {std::tuple<const char*, std::array<int, 3>, double, double>{"curve", kCurve, 0.002, 0.05},
        {"targets", kTarget, 0.0005, 0.05},
        {"k (red)", kRed, 0.0003, 0.05},
        {"m (green)", kGreen, 0.0005, 0.05},
        {"b (blue)", kBlue, 0.0005, 0.05}}) {
    const double share = static_cast<double>(count(image, colour)) / pixels;
    std::cout << name << ": " << 100.0 * share << " % of the pixels\n";
    EXPECT_GT(share, low) << name;
    EXPECT_LT(share, high) << name;
  }
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"table1.tsv", "t1.png"})) << "no temporary file left";
}

TEST_F(RenderPng, FramesEveryThinsTheFrames) {
  // Same frame length, a frame at every 3rd pose (174 frames) against every 9th (58): about 3 times the
  // normal segments; overlaps and the curve hiding some of them keep it under 3.
  const Image sparse = render("sparse.png", "--width 800 --height 600 --frames-every 9 --frame-length 5");
  const Image dense = render("dense.png", "--width 800 --height 600 --frames-every 3 --frame-length 5");
  for (const auto& [name, colour] :
       {std::pair<const char*, std::array<int, 3>>{"b (blue)", kBlue}, {"m (green)", kGreen}}) {
    const double ratio =
        static_cast<double>(count(dense, colour)) / static_cast<double>(count(sparse, colour));
    EXPECT_GT(ratio, 2.0) << name;
    EXPECT_LT(ratio, 3.3) << name;
  }
  // k lies along the curve: denser frames cover more of it in red, but consecutive k segments overlap
  // (5 long, 2.5 apart at every 3rd pose), so less than 3 times.
  EXPECT_GT(count(dense, kRed), 3 * count(sparse, kRed) / 2);
  EXPECT_LT(count(dense, kCurve), count(sparse, kCurve));
}

TEST_F(RenderPng, ViewChangesTheImage) {
  const Image iso = render("iso.png", "--width 400 --height 400");
  const Image top = render("top.png", "--width 400 --height 400 --view z --no-legend");
  const Image same = render("same.png", "--width 400 --height 400 --view 45,30");
  const Image bare = render("bare.png", "--width 400 --height 400 --no-legend");
  std::size_t differ = 0, differ_same = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      differ += distance(iso.at(x, y), top.at(x, y)) > 30.0 ? 1 : 0;
      differ_same += distance(iso.at(x, y), same.at(x, y)) > 30.0 ? 1 : 0;
    }
  EXPECT_GT(differ, 400U * 400U / 50U) << "more than 2 % of the pixels change";
  EXPECT_EQ(differ_same, 0U) << "iso is azimuth 45, elevation 30";
  // The key is text in the top left corner: there, and only there, --no-legend changes the picture.
  std::size_t key = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x)
      if (distance(iso.at(x, y), bare.at(x, y)) > 30.0) {
        ++key;
        EXPECT_TRUE(x < 200 && y < 100) << x << "," << y;
      }
  EXPECT_GT(key, 100U);
  // From above, Table 1 is a ring: its middle is empty, and the drawing fills the square picture to the
  // 6 % margin of the camera fit (the frames stick out radially on every side).
  int x0 = 400, x1 = -1, y0 = 400, y1 = -1;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x)
      if (distance(top.at(x, y), kWhite) > 30.0) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  EXPECT_NEAR(std::max(x1 - x0 + 1, y1 - y0 + 1), 400.0 / 1.06, 8.0);
  for (int y = 150; y < 250; ++y)
    for (int x = 150; x < 250; ++x) ASSERT_LE(distance(top.at(x, y), kWhite), 10.0) << x << "," << y;
}

TEST_F(RenderPng, PlanPngDrawsThePlannedPoses) {
  const CliRun planned = run(
      dir_, "plan table1.tsv -o poses.csv --report r.json --png plan.png --width 320 --height 240 --view x");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const Image from_plan = readPng(dir_ / "plan.png");
  EXPECT_EQ(from_plan.width, 320);
  EXPECT_EQ(from_plan.height, 240);
  // The same poses through render --poses, with the report's flagged target intervals, give the same
  // picture, pixel for pixel; without them the flagged stretches are not magenta.
  std::string flagged;
  std::ifstream report_file(dir_ / "r.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  for (const auto& segment : report["adequacy"]["segments"])
    if (segment["flagged"].get<bool>())
      flagged += (flagged.empty() ? "" : ",") + std::to_string(segment["segment"].get<int>());
  ASSERT_FALSE(flagged.empty()) << "Table 1 has target intervals to fill (its two 16 mm gaps)";
  const Image from_csv = render(
      "csv.png", "--poses poses.csv --flagged-segments " + flagged + " --width 320 --height 240 --view x");
  EXPECT_EQ(from_plan.rgb, from_csv.rgb);
  const Image unflagged = render("plain.png", "--poses poses.csv --width 320 --height 240 --view x");
  std::size_t magenta = 0, magenta_plain = 0;
  for (std::size_t i = 0; i + 2 < from_plan.rgb.size(); i += 3) {
    const auto is_magenta = [&](const Image& image) {
      return image.rgb[i] > 150 && image.rgb[i + 1] < 80 && image.rgb[i + 2] > 150;
    };
    magenta += is_magenta(from_plan) ? 1 : 0;
    magenta_plain += is_magenta(unflagged) ? 1 : 0;
  }
  EXPECT_GT(magenta, 50u);
  EXPECT_LT(magenta_plain, magenta / 10);
  EXPECT_EQ(entries(dir_),
            (std::set<std::string>{"table1.tsv", "poses.csv", "r.json", "plan.png", "csv.png", "plain.png"}));
}

TEST_F(RenderPng, TheStepsARobotCannotReachAreCyanInPlanAndRender) {
  // Table 1 standing upright in front of a UR5e with a straight 100 mm tool: the tool points along the
  // wrist's axis over one stretch (a wrist singularity, poses 399-417 of the tool path).
  const std::string robot = "--robot ur5e --base 500,0,200,0,0,0 --tool 0,0,100,0,0,0 --joints j.csv";
  const CliRun planned = run(dir_, "plan table1.tsv -o poses.csv " + robot +
                                       " --png plan.png --width 320 --height 240 --view x --quiet");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const Image from_plan = readPng(dir_ / "plan.png");
  const Image from_joints =
      render("joints.png", "--poses poses.csv --joints j.csv --width 320 --height 240 --view x");
  const Image plain = render("plain.png", "--poses poses.csv --width 320 --height 240 --view x");
  std::size_t cyan = 0, cyan_joints = 0, cyan_plain = 0;
  for (std::size_t i = 0; i + 2 < from_plan.rgb.size(); i += 3) {
    const auto is_cyan = [&](const Image& image) {
      return image.rgb[i] < 60 && image.rgb[i + 1] > 150 && image.rgb[i + 2] > 180;
    };
    cyan += is_cyan(from_plan) ? 1 : 0;
    cyan_joints += is_cyan(from_joints) ? 1 : 0;
    cyan_plain += is_cyan(plain) ? 1 : 0;
  }
  EXPECT_GT(cyan, 10u);
  EXPECT_GT(cyan_joints, 10u);
  EXPECT_EQ(cyan_plain, 0u);
}

struct BadRender {
  const char* args;
  int exit_code;
  const char* message;
};

TEST_F(RenderPng, BadInputOneErrorNothingWritten) {
  std::ofstream(dir_ / "bad_poses.csv") << "x,y,z\n1,2,3\n";
  const BadRender cases[] = {
      {"render table1.tsv -o out.png --view top", 2, "--view: 'top' is not a view; expected iso, x, y, z"},
      {"render table1.tsv -o out.png --view 10,95", 2, "elevation 95 is out of range"},
      {"render table1.tsv -o out.png --width 0", 2,
       "--width: '0' is out of range; expected a whole number in [16, 8192]"},
      {"render table1.tsv -o out.png --height 0", 2,
       "--height: '0' is out of range; expected a whole number in [16, 8192]"},
      {"render table1.tsv -o out.png --width 100000", 2,
       "--width: '100000' is out of range; expected a whole number in [16, 8192]"},
      {"render table1.tsv -o out.png --height 9000", 2, "--height: '9000' is out of range"},
      {"render table1.tsv -o out.png --frames-every -2", 2, "--frames-every"},
      {"render missing.tsv -o out.png", 3, "missing.tsv: no such file"},
      {"render table1.tsv --poses missing.csv -o out.png", 3, "missing.csv: no such file"},
      {"render table1.tsv --poses bad_poses.csv -o out.png", 3, "bad_poses.csv:1: no column 'kx'"},
      {"render table1.tsv -o out.jpg", 2, "expected a file name ending in .png"},
      {"render table1.tsv -o nofolder/out.png", 5, "does not exist"},
      {"render table1.tsv", 2, "--output is required"},
      {"plan table1.tsv -o poses.csv --png out.png --view top", 2, "--view: 'top' is not a view"},
      {"plan table1.tsv -o poses.csv --png out.png --width 0", 2, "--width: '0' is out of range"},
      {"plan table1.tsv -o poses.csv --width 640", 2, "--width requires --png"},
      {"plan table1.tsv -o poses.csv --png poses.csv", 5, "is the input file"},
  };
  const std::set<std::string> before = entries(dir_);
  for (const auto& c : cases) {
    const CliRun r = run(dir_, c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("spacecurve: ", 0), 0U) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_EQ(entries(dir_), before) << c.args;
  }
}

TEST_F(RenderPng, NoDisplayAndNoXvfbIsOneClearError) {
  const std::set<std::string> before = entries(dir_);
  for (const char* args : {"render table1.tsv -o out.png", "plan table1.tsv -o poses.csv --png out.png"}) {
    const CliRun r = run(dir_, args, "env DISPLAY= PATH=/nonexistent");
    EXPECT_EQ(r.exit_code, 5) << args << "\n" << r.err;
    EXPECT_EQ(r.err,
              "spacecurve: no X display ($DISPLAY is not set) and Xvfb could not be started; expected a "
              "display or the package xvfb installed (scripts/install-deps.sh)\n")
        << args;
    EXPECT_EQ(entries(dir_), before) << args << ": nothing written, not even the pose CSV";
  }
}

// --- a signal during plan --png (issue 17) ------------------------------------------------------------

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The pid of a live process whose command line holds `needle` (its arguments joined by NULs), or 0.
pid_t findProcess(const std::string& needle) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (fileText(e.path() / "cmdline").find(needle) != std::string::npos &&
        fileText(e.path() / "stat").find(") Z ") == std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

// The child of `parent` (the renderer's Xvfb), or 0.
pid_t childOf(pid_t parent) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string status = fileText(e.path() / "status");
    if (status.find("\nPPid:\t" + std::to_string(parent) + "\n") != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

bool alive(pid_t pid) {
  return ::kill(pid, 0) == 0 &&
         fileText("/proc/" + std::to_string(pid) + "/stat").find(") Z ") == std::string::npos;
}

void sleepFor(double seconds) {
  const timespec t{static_cast<time_t>(seconds), static_cast<long>((seconds - std::floor(seconds)) * 1e9)};
  ::nanosleep(&t, nullptr);
}

// SIGTERM mid-run left a spacecurve-poses-XXXXXX file in the temporary folder, and the orphaned
// spacecurve-render then published p.png for poses that were never written. Now the renderer (and its
// Xvfb) end with the program, and neither the picture, the CSV nor a temporary file is left.
TEST_F(RenderPng, ASignalDuringPlanPngEndsTheRendererAndLeavesNothing) {
  const fs::path tmp = dir_ / "tmp";
  fs::create_directories(tmp);
  const std::string png = (dir_ / "p.png").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir_.c_str()) != 0) ::_exit(126);
    ::setenv("TMPDIR", tmp.c_str(), 1);
    ::setenv("DISPLAY", "", 1);  // its own Xvfb: a few tenths of a second to catch it in
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::execl(SPACECURVE_CLI, SPACECURVE_CLI, "plan", "table1.tsv", "-o", "out.csv", "--report", "r.json",
            "--png", png.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  pid_t renderer = 0, xvfb = 0;
  for (int tick = 0; tick < 2000 && renderer == 0; ++tick, sleepFor(0.01))
    renderer = findProcess("--output=" + png);
  ASSERT_NE(renderer, 0) << "the renderer never started";
  for (int tick = 0; tick < 300 && xvfb == 0 && alive(renderer); ++tick, sleepFor(0.01))
    xvfb = childOf(renderer);
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  for (int tick = 0; tick < 500 && (alive(renderer) || (xvfb != 0 && alive(xvfb))); ++tick) sleepFor(0.01);
  EXPECT_FALSE(alive(renderer)) << "the renderer outlived the program";
  if (xvfb != 0) {
    EXPECT_FALSE(alive(xvfb)) << "Xvfb outlived the renderer";
  }
  sleepFor(0.2);  // time for an orphan to publish, were there one
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"table1.tsv", "tmp"}));
  EXPECT_TRUE(fs::is_empty(tmp)) << "a temporary pose file was left";
}

}  // namespace
