#pragma once
// `spacecurve fit-cylinder`: recovers the cylinder of a point file and prints it (text or JSON).

#include <string>

#include <CLI/CLI.hpp>

#include "cylinder_options.h"
#include "spacecurve/fitting/plane_removal.h"

namespace spacecurve::tools {

struct FitCylinderOptions {
  std::string input;
  std::string output;  ///< JSON file; empty: standard output
  std::string columns;
  bool json = false;
  CylinderOptions cylinder;
  fitting::PlaneRemovalConfig planes{0};
};

CLI::App* addFitCylinderCommand(CLI::App& app, FitCylinderOptions& options);
void runFitCylinder(FitCylinderOptions& options);

}  // namespace spacecurve::tools
