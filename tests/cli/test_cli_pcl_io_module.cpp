// The command line's PCL I/O module (io/src/pcl_io.h): loaded only when a file needs it, and one error
// line naming it when it is missing. Ground truth: the dynamic loader's own record (LD_DEBUG=files) of
// the libraries it mapped, and files written by one path and read back by the other.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_run.h"
#include "support/scratch_dir.h"

namespace spacecurve::test {
namespace {

class PclIoModule : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = spacecurve::test::scratchDir("pcl_io_module");
    fs::copy_file(fs::path(SPACECURVE_SAMPLES_DIR) / "seed_table1.tsv", dir_ / "in.tsv");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The libraries the dynamic loader mapped during a run ("file=<name> [0]; needed by / dynamically loaded
// by").
std::string loaded(const CliRun& run) {
  std::string out;
  std::size_t at = 0;
  while ((at = run.err.find("file=", at)) != std::string::npos) {
    const std::size_t end = run.err.find_first_of(" \n", at);
    out += run.err.substr(at + 5, end - at - 5) + "\n";
    at = end;
  }
  return out;
}

TEST_F(PclIoModule, PlanOnTextAndPlainPcdMapsNoPclIo) {
  const CliRun text = runCli(dir_, "plan in.tsv -o a.csv", "LD_DEBUG=files");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(loaded(text).find("libc.so"), std::string::npos) << "LD_DEBUG gave no record:\n" << text.err;
  EXPECT_EQ(loaded(text).find("pcl_io"), std::string::npos) << loaded(text);
  EXPECT_EQ(loaded(text).find("vtk"), std::string::npos) << loaded(text);
  // A binary PCD, written through the module, is read back by the fast reader: no module then.
  ASSERT_EQ(runCli(dir_, "convert in.tsv b.pcd --pcd-format binary").exit_code, 0);
  const CliRun pcd = runCli(dir_, "plan b.pcd -o b.csv", "LD_DEBUG=files");
  ASSERT_EQ(pcd.exit_code, 0) << pcd.err;
  EXPECT_EQ(loaded(pcd).find("pcl_io"), std::string::npos) << loaded(pcd);
}

TEST_F(PclIoModule, PlyAndCompressedPcdLoadTheModuleAndGiveTheSamePoses) {
  // The same float32 points three ways: a binary PCD for the fast reader (no module), a PLY and a
  // compressed PCD for PCL's readers (the module); all three must give the same poses.
  ASSERT_EQ(runCli(dir_, "convert in.tsv b.pcd --pcd-format binary").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "plan b.pcd -o fast.csv").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "convert in.tsv c.ply").exit_code, 0);
  ASSERT_EQ(runCli(dir_, "convert in.tsv c.pcd --pcd-format binary_compressed").exit_code, 0);
  for (const std::string input : {"c.ply", "c.pcd"}) {
    const CliRun run = runCli(dir_, "plan " + input + " -o " + input + ".csv", "LD_DEBUG=files");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(loaded(run).find("spacecurve_pcl_io.so"), std::string::npos) << input << "\n" << loaded(run);
    EXPECT_NE(loaded(run).find("libpcl_io"), std::string::npos) << input << "\n" << loaded(run);
    EXPECT_EQ(readFile(dir_ / (input + ".csv")), readFile(dir_ / "fast.csv")) << input;
  }
}

TEST_F(PclIoModule, MissingModuleIsOneErrorLineNamingIt) {
  // The program alone in a folder: no module beside it, none in ../lib/spacecurve.
  const fs::path lone = dir_ / "bin" / "spacecurve";
  fs::create_directories(lone.parent_path());
  fs::copy_file(SPACECURVE_CLI, lone);
  ASSERT_EQ(runCli(dir_, "convert in.tsv c.ply").exit_code, 0);
  const fs::path err = dir_ / "lone.stderr";
  const auto run = [&](const std::string& args) {
    const std::string command = "cd '" + dir_.string() + "' && '" + lone.string() + "' " + args + " 2>'" +
                                err.string() + "' >/dev/null";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("plan in.tsv -o a.csv"), 0) << readFile(err);  // text needs no module
  EXPECT_EQ(run("plan c.ply -o b.csv"), 3);
  const std::string line = readFile(err);
  EXPECT_EQ(line.rfind("spacecurve: spacecurve_pcl_io.so: not found (looked for " +
                           (lone.parent_path() / "spacecurve_pcl_io.so").string(),
                       0),
            0u)
      << line;
  EXPECT_NE(line.find((dir_ / "lib" / "spacecurve" / "spacecurve_pcl_io.so").string()), std::string::npos)
      << line;
  EXPECT_NE(line.find("; expected PCL's I/O module"), std::string::npos) << line;
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
  EXPECT_FALSE(fs::exists(dir_ / "b.csv"));
  EXPECT_EQ(run("convert in.tsv d.pcd"), 3);
  EXPECT_NE(readFile(err).find("spacecurve_pcl_io.so: not found"), std::string::npos) << readFile(err);
  EXPECT_FALSE(fs::exists(dir_ / "d.pcd"));
}

}  // namespace
}  // namespace spacecurve::test
