#pragma once
// `spacecurve render`: a PNG of target points, the planned path and its frames (the paper's Fig. 5).
// The options are parsed and checked here; the drawing is done by the spacecurve-render program (VTK).

#include <CLI/CLI.hpp>

#include "render_options.h"

namespace spacecurve::tools {

CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& options);

/// Checks the options and replaces this process by spacecurve-render; throws spacecurve::Error.
[[noreturn]] void runRenderCommand(RenderCommandOptions& options);

}  // namespace spacecurve::tools
