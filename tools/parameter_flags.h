#pragma once
// Library errors name configuration parameters in backquotes (`speed`, `sampling.step`: see ConfigError in
// spacecurve/common/error.h), never command-line flags. The command line shows each as the option of the
// running command that sets it, and a --config file error at the line that set the parameter at fault.

#include <string>

#include <CLI/CLI.hpp>

namespace spacecurve::tools {

/// The option of `command` that sets library parameter `parameter` ("--speed" for "speed" and
/// "timing.speed"), or "" when no option of it does.
std::string flagFor(const CLI::App& command, const std::string& parameter);

/// `message` with every backquoted parameter that an option of `command` sets written as that option; other
/// backquoted names are left as they are.
std::string withFlags(const CLI::App& command, const std::string& message);

}  // namespace spacecurve::tools
