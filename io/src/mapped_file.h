#pragma once
// A read-only memory map of a whole regular file, unmapped on destruction.

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace spacecurve::io::detail {

/// Bookkeeping for io::installMappedInputGuard (mapped_file.cpp): which file is mapped now.
void noteMapped(const std::string& path);
void noteUnmapped();

/// The bytes of `path`, mapped read-only (empty when the file is empty, not a regular file or cannot be
/// mapped). Pages are faulted in by whoever reads them first, so threads that read disjoint parts map
/// their parts in parallel. A file truncated while mapped raises SIGBUS on the next page read; programs turn
/// that into an error line with io::installMappedInputGuard().
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      const auto size = static_cast<std::size_t>(st.st_size);
      void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<const char*>(p);
        size_ = size;
        noteMapped(path);
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (!data_) return;
    ::munmap(const_cast<char*>(data_), size_);
    noteUnmapped();
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  /// False if the file is empty or could not be opened or mapped.
  bool mapped() const { return data_ != nullptr; }
  std::string_view text() const { return {data_ ? data_ : "", size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace spacecurve::io::detail
