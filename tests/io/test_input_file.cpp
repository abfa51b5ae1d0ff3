// The one opening rule of every input (issue 17): a regular file within its size limit, checked without
// reading a byte and without blocking (a FIFO as --config or --scene waited forever, /dev/zero as --scene
// was read to 16.8 GB).
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "spacecurve/clearance/octree_file.h"
#include "spacecurve/common/error.h"
#include "spacecurve/io/input_file.h"
#include "spacecurve/io/point_reader.h"
#include "spacecurve/writers/pose_csv_reader.h"
#include "support/scratch_dir.h"

namespace spacecurve::io {
namespace {
namespace fs = std::filesystem;

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("input"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  // The message of checkInputFile(`name`), "" if it passes.
  std::string refusal(const std::string& file, const InputKind& kind = kPointFile) const {
    try {
      checkInputFile(file, kind);
    } catch (const InputError& e) {
      return e.what();
    }
    return {};
  }
  fs::path dir_;
};

TEST_F(InputFileTest, ARegularFileAndALinkToOnePass) {
  std::ofstream(path("in.csv")) << "1,2,3\n";
  fs::create_symlink("in.csv", path("link.csv"));
  EXPECT_EQ(checkInputFile(path("in.csv"), kPointFile), 6u);
  EXPECT_EQ(checkInputFile(path("link.csv"), kPointFile), 6u);
}

TEST_F(InputFileTest, EverythingElseIsRefusedByName) {
  fs::create_directories(path("folder.csv"));
  ASSERT_EQ(::mkfifo(path("fifo.yaml").c_str(), 0600), 0);
  fs::create_symlink("fifo.yaml", path("fifo.bt"));
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", path("sock.csv").c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ::close(fd);
  EXPECT_NE(refusal(path("missing.csv")).find("missing.csv: no such file; expected an existing point file"),
            std::string::npos);
  EXPECT_NE(refusal(path("folder.csv")).find("folder.csv: is a directory; expected a point file"),
            std::string::npos);
  EXPECT_NE(refusal(path("fifo.yaml"), kConfigFile)
                .find("fifo.yaml: is a FIFO (named pipe), not a regular file; expected a YAML option file"),
            std::string::npos);
  EXPECT_NE(refusal(path("fifo.bt"), kOctreeFile)
                .find("fifo.bt: is a FIFO (named pipe), not a regular file; expected an octree file"),
            std::string::npos);
  EXPECT_NE(refusal(path("sock.csv")).find("sock.csv: is a socket, not a regular file"), std::string::npos);
  // A device node made here (root only), never the system's.
  if (::mknod(path("zero.bt").c_str(), S_IFCHR | 0666, makedev(1, 5)) == 0) {
    EXPECT_NE(
        refusal(path("zero.bt"), kOctreeFile).find("zero.bt: is a character device, not a regular file"),
        std::string::npos);
  }
  // The readers apply the rule themselves: none of these blocks or reads.
  EXPECT_THROW(readPoints(path("fifo.yaml")), InputError);
  EXPECT_THROW(writers::readPoseCsv(path("fifo.yaml")), InputError);
  EXPECT_THROW(clearance::readOctree(path("fifo.bt")), InputError);
  EXPECT_THROW(clearance::readScene(path("fifo.bt"), 1.0), InputError);
}

TEST_F(InputFileTest, AFileBeyondItsLimitIsRefusedBeforeItIsRead) {
  std::ofstream(path("plan.yaml")) << std::string(kConfigFile.max_bytes + 1, '#');
  EXPECT_NE(refusal(path("plan.yaml"), kConfigFile)
                .find("plan.yaml: is 1 MiB (1048577 bytes); expected a YAML option file of at most 1 MiB"),
            std::string::npos)
      << refusal(path("plan.yaml"), kConfigFile);
  // A sparse point file of 65 GiB: refused at once, from its size (no byte of it exists on disk).
  const int fd = ::open(path("huge.csv").c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  const bool sparse =
      ::ftruncate(fd, static_cast<off_t>(kPointFile.max_bytes + (std::uint64_t{1} << 30))) == 0;
  ::close(fd);
  if (!sparse) GTEST_SKIP() << "no sparse files here";
  try {
    readPoints(path("huge.csv"));
    ADD_FAILURE() << "a 65 GiB point file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "huge.csv: is 65 GiB (69793218560 bytes); expected a point file of at most 64 GiB"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spacecurve::io
