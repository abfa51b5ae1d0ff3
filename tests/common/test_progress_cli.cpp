// `spacecurve plan` and its stderr: off a terminal no bar is drawn; --quiet silences the summary line too.
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cli/cli_run.h"
#include "support/scratch_dir.h"

namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int planTable1(const fs::path& dir, const std::string& extra) {
  const std::string command = "cd '" + dir.string() +
                              "' && '" SPACECURVE_CLI "' plan '" SPACECURVE_SAMPLES_DIR
                              "/seed_table1.tsv' -o poses.csv " +
                              extra + " 2>stderr.txt";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ProgressCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("progress"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ProgressCli, NoBarWhenStderrIsAFile) {
  ASSERT_EQ(planTable1(dir_, ""), 0);
  const std::string err = slurp(dir_ / "stderr.txt");
  EXPECT_EQ(err.find('\r'), std::string::npos) << err;
  EXPECT_EQ(err.find('\033'), std::string::npos) << err;
  EXPECT_EQ(err.rfind("spacecurve plan: 62 points read", 0), 0U) << err;
  EXPECT_EQ(spacecurve::test::linesBesidesWarnings(err), 1) << err;
}

TEST_F(ProgressCli, QuietSilencesTheSummaryButNotTheOutput) {
  ASSERT_EQ(planTable1(dir_, "--quiet"), 0);
  EXPECT_EQ(slurp(dir_ / "stderr.txt"), "");
  const std::string csv = slurp(dir_ / "poses.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 521);  // header + 520 poses
}

TEST_F(ProgressCli, QuietKeepsErrors) {
  const std::string command =
      "cd '" + dir_.string() + "' && '" SPACECURVE_CLI "' plan missing.tsv --quiet 2>stderr.txt";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(slurp(dir_ / "stderr.txt").rfind("spacecurve: missing.tsv: no such file", 0), 0U);
}

}  // namespace
