#pragma once
// Comma-separated option values ("nx,ny,nz", "3,4,5").

#include <sstream>
#include <string>
#include <vector>

namespace spacecurve::tools {

/// The comma-separated items of `text`; none for an empty string.
inline std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  if (text.back() == ',') out.emplace_back();
  return out;
}

}  // namespace spacecurve::tools
