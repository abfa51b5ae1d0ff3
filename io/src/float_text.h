#pragma once
// The shortest decimal text of a float (point writers, text and PCD).

#include <array>
#include <charconv>
#include <string>

namespace spacecurve::io::detail {

/// Shortest text that reads back to the same float; -0 as 0.
inline std::string formatFloat(float value) {
  if (value == 0.0f) value = 0.0f;
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), ec == std::errc() ? end : buffer.data());
}

}  // namespace spacecurve::io::detail
