#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/atomic_file.h"

namespace spacecurve::io {
namespace {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("spacecurve_atomic_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {})); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, AppearsOnlyOnCommit) {
  const std::string path = (dir_ / "out.csv").string();
  {
    AtomicFile file(path);
    file.stream() << "hello\n";
    EXPECT_FALSE(fs::exists(path));
    file.commit();
  }
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "hello\n");
  EXPECT_EQ(entries(), 1u);  // no temporary left
}

TEST_F(AtomicFileTest, LeavesNothingWithoutCommit) {
  const std::string path = (dir_ / "out.csv").string();
  { AtomicFile file(path); file.stream() << "partial"; }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, CheckOutputPathRejectsMissingFolderFolderAndInput) {
  const std::string input = (dir_ / "in.csv").string();
  std::ofstream(input) << "1,2,3\n";
  EXPECT_THROW(checkOutputPath((dir_ / "missing" / "out.csv").string(), {input}), OutputError);
  EXPECT_THROW(checkOutputPath(dir_.string(), {input}), OutputError);
  EXPECT_THROW(checkOutputPath(input, {input}), OutputError);
  EXPECT_THROW(checkOutputPath((dir_ / "." / "in.csv").string(), {input}), OutputError);
  EXPECT_NO_THROW(checkOutputPath((dir_ / "out.csv").string(), {input}));
}

}  // namespace
}  // namespace spacecurve::io
