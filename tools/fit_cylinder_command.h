#pragma once
// `spacecurve fit-cylinder`: recovers the cylinder of a point file and prints it (text or JSON).

#include <string>

#include <CLI/CLI.hpp>

#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/fitting/plane_removal.h"

namespace spacecurve::tools {

struct FitCylinderOptions {
  std::string input;
  std::string output;  ///< JSON file; empty: standard output
  std::string columns;
  std::string axis_prior;
  bool json = false;
  fitting::CylinderFitConfig config;
  fitting::PlaneRemovalConfig planes{0};
};

CLI::App* addFitCylinderCommand(CLI::App& app, FitCylinderOptions& options);
void runFitCylinder(FitCylinderOptions& options);

/// Parses "x,y,z" into a vector; throws ConfigError naming `what` otherwise.
Eigen::Vector3d parseVector(const std::string& text, const std::string& what);

}  // namespace spacecurve::tools
