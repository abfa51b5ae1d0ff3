#pragma once
/// \file huge_pages.h
/// \brief Asks the kernel to back a large, not yet touched buffer with transparent huge pages.

#include <cstddef>
#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace spacecurve {

/// \brief madvise(MADV_HUGEPAGE) on the whole pages inside `[data, data + bytes)`, for buffers of 4 MiB and
/// more; a hint only (nothing happens where THP is off or not Linux). Call it before the buffer is first
/// written: one fault then maps (and zeroes) 2 MiB instead of 4 KiB, which is most of the cost of filling
/// a fresh output array of hundreds of MB at memory speed.
inline void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kPage = 4096;
  if (bytes < (std::size_t{4} << 20)) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace spacecurve
