#pragma once
// The options every benchmark program takes: --sizes a,b,c --repeat N --threads N.

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace spacecurve::bench {

struct Args {
  std::vector<std::size_t> sizes;
  int repeat = 3;
  int threads = 2;
};

/// Parses `--sizes`, `--repeat`, `--threads`; `extra(name, value)` sees every other `--name value` pair.
template <class Extra>
Args parseArgs(int argc, char** argv, Args defaults, Extra&& extra) {
  Args args = defaults;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string name = argv[i], value = argv[i + 1];
    if (name == "--repeat") {
      args.repeat = std::max(1, std::atoi(value.c_str()));
    } else if (name == "--threads") {
      args.threads = std::max(1, std::atoi(value.c_str()));
    } else if (name == "--sizes") {
      args.sizes.clear();
      for (std::size_t a = 0; a < value.size();) {
        const std::size_t b = std::min(value.find(',', a), value.size());
        args.sizes.push_back(std::stoull(value.substr(a, b - a)));
        a = b + 1;
      }
    } else {
      extra(name, value);
    }
  }
  return args;
}

}  // namespace spacecurve::bench
