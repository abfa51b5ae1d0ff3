#pragma once
// `spacecurve fit-cylinder`: recovers the cylinder of a point file, or every cylinder of a scan (--all), and
// prints it (text or JSON) or writes it (-o: the JSON, the inlier indices or a labelled cloud).

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

#include "cylinder_options.h"
#include "spacecurve/fitting/plane_removal.h"

namespace spacecurve::tools {

struct FitCylinderOptions {
  std::string input;
  std::string output;          ///< file for `write`; empty: the JSON or text on standard output
  std::string write = "json";  ///< what -o holds: json | indices | labels
  std::string columns;
  bool json = false;
  bool all = false;               ///< every cylinder found (at most max_cylinders)
  std::size_t max_cylinders = 0;  ///< > 0: up to this many cylinders (implies all)
  CylinderOptions cylinder;
  std::string remove_planes = "auto";  ///< "auto" or a count 0-10
  std::string viewpoint = "auto";      ///< "auto", "none" or x,y,z: CylinderFitConfig::viewpoint
  fitting::PlaneRemovalConfig planes{0};
};

CLI::App* addFitCylinderCommand(CLI::App& app, FitCylinderOptions& options);
void runFitCylinder(FitCylinderOptions& options);

}  // namespace spacecurve::tools
