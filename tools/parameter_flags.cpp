#include "parameter_flags.h"

#include <algorithm>
#include <map>

namespace spacecurve::tools {
namespace {

// Parameters whose option is not their name with '-' for '_' (the last component of a dotted name).
const std::map<std::string, std::string>& renamed() {
  static const std::map<std::string, std::string> kRenamed = {
      {"max_angle_deg", "--max-angle"},
      {"max_tangent_error_deg", "--max-tangent-error"},
      {"max_distance", "--max-surface-distance"},
      {"surface", "--surface-cloud"},
      {"pcd", "--pcd-format"},
      {"ply", "--ply-format"},
      {"distance_threshold", "--threshold"},
      {"axis_prior_max_angle_deg", "--prior-angle"},
      {"min_inlier_fraction", "--min-inliers"},
      {"choice.point", "--cylinder-near"},
      {"program_name", "--name"},
  };
  return kRenamed;
}

}  // namespace

std::string flagFor(const CLI::App& command, const std::string& parameter) {
  const std::string last =
      parameter.substr(parameter.rfind('.') == std::string::npos ? 0 : parameter.rfind('.') + 1);
  std::string flag;
  if (const auto whole = renamed().find(parameter); whole != renamed().end()) {
    flag = whole->second;
  } else if (const auto it = renamed().find(last); it != renamed().end()) {
    flag = it->second;
  } else {
    flag = "--" + last;
    std::replace(flag.begin(), flag.end(), '_', '-');
  }
  return command.get_option_no_throw(flag) != nullptr ? flag : std::string();
}

std::string withFlags(const CLI::App& command, const std::string& message) {
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    const std::size_t open = message.find('`', at);
    const std::size_t close = open == std::string::npos ? std::string::npos : message.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string name = message.substr(open + 1, close - open - 1);
    const std::string flag = name.empty() ? std::string() : flagFor(command, name);
    out += message.substr(at, open - at) + (flag.empty() ? message.substr(open, close - open + 1) : flag);
    at = close + 1;
  }
  return out + message.substr(std::min(at, message.size()));
}

}  // namespace spacecurve::tools
