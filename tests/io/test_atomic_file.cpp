#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/atomic_file.h"
#include "support/scratch_dir.h"

namespace spacecurve::io {
namespace {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("atomic"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  std::string read(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
  }
  // A device node in the scratch folder, never the system's /dev: needs root (CAP_MKNOD); false otherwise.
  bool makeNode(const std::string& name, mode_t type, unsigned major, unsigned minor) const {
    return ::mknod((dir_ / name).c_str(), type | 0666, makedev(major, minor)) == 0;
  }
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
  {
    AtomicFile file(path);
    file.stream() << "partial";
  }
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

// Issue 17: `--report /dev/full` as root turned /dev/full into a 3 KB JSON file (the temporary file was
// created in /dev and renamed over the node). A character device is written in place and stays a device.
// An output path of kilobytes and control bytes in a folder that does not exist was echoed whole, twice
// (fuzz_options: a 2,670-byte value gave a 4,100-character message): cut and escaped, one line.
TEST_F(AtomicFileTest, AHugeControlBytePathIsNamedOnOneShortLine) {
  const std::string folder = "no\nsuch" + std::string(2000, '7') + "\x01";
  try {
    checkOutputPath(folder + "/out.csv", {});
    ADD_FAILURE() << "a missing folder was taken";
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_LT(what.size(), 300u) << what;
    EXPECT_NE(what.find("does not exist; expected an existing folder"), std::string::npos) << what;
    EXPECT_NE(what.find("no\\x0asuch777"), std::string::npos) << what;  // the start, escaped
    for (const char c : what) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << what;
  }
  // A plain path of a sane length is shown as given.
  try {
    checkOutputPath((dir_ / "missing" / "out.csv").string(), {});
    ADD_FAILURE() << "a missing folder was taken";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "missing" / "out.csv").string() + ": folder '", 0), 0u)
        << e.what();
  }
}

TEST_F(AtomicFileTest, ACharacterDeviceIsWrittenInPlaceAndStaysADevice) {
  if (!makeNode("null", S_IFCHR, 1, 3) || !makeNode("full", S_IFCHR, 1, 7))
    GTEST_SKIP() << "mknod needs root";
  const std::string null = (dir_ / "null").string(), full = (dir_ / "full").string();
  EXPECT_TRUE(writtenInPlace(null));
  EXPECT_NO_THROW(checkOutputPath(null, {}));
  {
    AtomicFile file(null);
    EXPECT_TRUE(file.inPlace());
    file.stream() << std::string(1 << 20, 'x');
    file.commit();
  }
  AtomicFile file(full);
  file.stream() << "{}\n";
  try {
    file.commit();
    ADD_FAILURE() << "a write to a full device succeeded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("write failed (No space left on device)"), std::string::npos)
        << e.what();
  }
  for (const auto& node : {null, full}) {
    struct stat st {};
    ASSERT_EQ(::stat(node.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << node << " is no longer a device";
  }
  EXPECT_EQ(entries(), 2u);  // no temporary file beside them
}

TEST_F(AtomicFileTest, AFifoIsWrittenInPlace) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  {
    AtomicFile file(fifo.string());  // opens once the reader has
    file.stream() << "index,segment\n0,0\n";
    file.commit();
  }
  reader.join();
  EXPECT_EQ(received, "index,segment\n0,0\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, SocketsAndBlockDevicesAreRefusedWithOneLine) {
  const fs::path socket_path = dir_ / "sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ::close(fd);
  try {
    checkOutputPath(socket_path.string(), {});
    ADD_FAILURE() << "a socket was accepted as an output";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("sock: is a socket; expected a regular file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(AtomicFile{socket_path.string()}, OutputError);
  const bool block = makeNode("loop", S_IFBLK, 7, 200);
  if (block) {
    EXPECT_THROW(checkOutputPath((dir_ / "loop").string(), {}), OutputError);
    EXPECT_THROW(AtomicFile{(dir_ / "loop").string()}, OutputError);
  }
  EXPECT_EQ(entries(), block ? 2u : 1u);  // nothing created beside them
}

// `-o` through a symbolic link replaced the link by a regular file; now the link stays and its target is
// written, even when the target does not exist yet.
TEST_F(AtomicFileTest, SymbolicLinksAreFollowedToTheirTarget) {
  std::ofstream(dir_ / "target.csv") << "old\n";
  fs::create_symlink("target.csv", dir_ / "link.csv");
  fs::create_symlink("new.csv", dir_ / "dangling.csv");
  for (const char* name : {"link.csv", "dangling.csv"}) {
    const std::string path = (dir_ / name).string();
    checkOutputPath(path, {});
    AtomicFile file(path);
    file.stream() << "new\n";
    file.commit();
    EXPECT_TRUE(fs::is_symlink(path)) << name;
  }
  EXPECT_EQ(read(dir_ / "target.csv"), "new\n");
  EXPECT_EQ(read(dir_ / "new.csv"), "new\n");
  EXPECT_EQ(entries(), 4u);
  fs::create_symlink("nowhere/x.csv", dir_ / "broken.csv");
  EXPECT_THROW(checkOutputPath((dir_ / "broken.csv").string(), {}),
               OutputError);  // its target's folder is missing
}

// An existing 0600 output came back 0644: a replaced file keeps its permission bits (and, as root, its
// owner).
TEST_F(AtomicFileTest, AReplacedFileKeepsItsModeAndOwner) {
  const fs::path path = dir_ / "secret.csv";
  for (const mode_t mode : {0600u, 0640u, 0444u}) {
    std::ofstream(path) << "old\n";
    ASSERT_EQ(::chmod(path.c_str(), mode), 0);
    const bool root = ::geteuid() == 0;
    if (root) {
      ASSERT_EQ(::chown(path.c_str(), 65534, 65534), 0);
    }
    AtomicFile file(path.string());
    file.stream() << "new\n";
    file.commit();
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, mode);
    if (root) {
      EXPECT_EQ(st.st_uid, 65534u);
    }
    EXPECT_EQ(read(path), "new\n");
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add);
    fs::remove(path);
  }
  // A new file gets the usual mode (0666 less the umask), not mkstemp's 0600.
  const mode_t mask = ::umask(022);
  AtomicFile fresh((dir_ / "fresh.csv").string());
  fresh.commit();
  ::umask(mask);
  EXPECT_EQ(fs::status(dir_ / "fresh.csv").permissions(), fs::perms(0644));
}

}  // namespace
}  // namespace spacecurve::io
