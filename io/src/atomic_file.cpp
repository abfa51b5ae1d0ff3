#include "spacecurve/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "spacecurve/common/error.h"

namespace spacecurve::io {
namespace fs = std::filesystem;

namespace {
fs::path folderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}
}  // namespace

void checkOutputPath(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) throw OutputError("output path is empty; expected a file name");
  std::error_code ec;
  const fs::path folder = folderOf(path);
  if (!fs::is_directory(folder, ec))
    throw OutputError(path + ": folder '" + folder.string() + "' does not exist; expected an existing folder");
  if (fs::is_directory(path, ec)) throw OutputError(path + ": is a folder; expected a file name");
  for (const auto& input : inputs)
    if (!input.empty() && sameFile(path, input))
      throw OutputError(path + ": is the input file; expected an output that does not overwrite an input");
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const fs::path target(path_);
  std::string pattern = (folderOf(path_) / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) throw OutputError(path_ + ": cannot create a temporary file beside it: " + std::strerror(errno) + "; expected a writable folder");
  ::close(fd);
  temp_path_ = pattern;
  stream_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    std::remove(temp_path_.c_str());
    throw OutputError(path_ + ": cannot open a temporary file for writing; expected a writable folder");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    stream_.close();
    std::remove(temp_path_.c_str());
  }
}

void AtomicFile::finish() {
  if (finished_) return;
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) throw OutputError(path_ + ": write failed (disk full?); expected room for the whole file");
  const int fd = ::open(temp_path_.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced) throw OutputError(path_ + ": cannot sync the finished file to disk: " + std::strerror(errno) + "; expected a working disk");
  finished_ = true;
}

void AtomicFile::commit() {
  finish();
  // mkstemp creates 0600; give the result the usual mode for a new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(temp_path_.c_str(), 0666 & ~mask);
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw OutputError(path_ + ": cannot rename the finished file into place: " + std::strerror(errno) + "; expected a writable folder");
  committed_ = true;
}

}  // namespace spacecurve::io
