#pragma once
/// \file radix_sort.h
/// \brief Stable least-significant-digit radix sort by a 64-bit key, and the order-preserving keys of
/// doubles: the ordering sorts ten million k-NN edges by length with it (a comparison sort took 1 s).

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace spacecurve::curves {

/// \brief A key whose unsigned order is the order of `x` (`-0.0` and `0.0` equal; NaNs after +inf).
inline std::uint64_t orderedKey(double x) {
  if (x == 0.0) x = 0.0;  // -0.0 compares equal to 0.0: one key for both
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}

/// \brief Sorts `items` by `key(item)` (a `std::uint64_t`), stably: items of equal keys keep their
/// order, so the result is unique (and the one of std::stable_sort). 8 passes of 8 bits at most; a
/// pass in which every key has the same digit is skipped. O(n) time, one scratch copy of `items`.
template <class T, class Key>
void radixSortByKey(std::vector<T>& items, Key key) {
  const std::size_t n = items.size();
  if (n < 2) return;
  std::vector<std::uint64_t> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = key(items[i]);
  std::vector<std::array<std::size_t, 256>> counts(8);
  for (auto& c : counts) c.fill(0);
  for (const std::uint64_t k : keys)
    for (int d = 0; d < 8; ++d) ++counts[static_cast<std::size_t>(d)][(k >> (8 * d)) & 0xff];
  std::vector<T> scratch(n);
  std::vector<std::uint64_t> scratch_keys(n);
  for (int d = 0; d < 8; ++d) {
    std::array<std::size_t, 256>& c = counts[static_cast<std::size_t>(d)];
    if (c[(keys[0] >> (8 * d)) & 0xff] == n) continue;  // one digit for all: nothing moves
    std::size_t sum = 0;
    for (std::size_t& v : c) {
      const std::size_t here = v;
      v = sum;
      sum += here;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t to = c[(keys[i] >> (8 * d)) & 0xff]++;
      scratch[to] = items[i];
      scratch_keys[to] = keys[i];
    }
    items.swap(scratch);
    keys.swap(scratch_keys);
  }
}

}  // namespace spacecurve::curves
