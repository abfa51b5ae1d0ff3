#pragma once
// --quiet: no progress bar and no summary line (errors are still printed).

#include <CLI/CLI.hpp>

namespace spacecurve::tools {

inline CLI::Option* addQuietFlag(CLI::App* cmd, bool& quiet) {
  return cmd->add_flag("-q,--quiet", quiet,
                       "No progress bar and no summary line on standard error (errors are still printed)");
}

}  // namespace spacecurve::tools
