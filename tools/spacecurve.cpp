// The `spacecurve` command line: parses options into configs, runs, turns errors into one line + exit code.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>
#include <pcl/console/print.h>

#include "error_line.h"
#include "fit_cylinder_command.h"
#include "plan_command.h"
#include "spacecurve/common/error.h"

int main(int argc, char** argv) {
  using spacecurve::ExitCode;
  CLI::App app{"spacecurve: robot tool poses along space curves through measured target points"};
  app.footer("Run 'spacecurve <command> --help' for a command's options and an example.");
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Let PCL print its own messages");
  spacecurve::tools::PlanOptions plan_options;
  CLI::App* plan = spacecurve::tools::addPlanCommand(app, plan_options);
  spacecurve::tools::FitCylinderOptions fit_options;
  CLI::App* fit = spacecurve::tools::addFitCylinderCommand(app, fit_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << spacecurve::tools::parseErrorLine(e) << "\n";
    return static_cast<int>(ExitCode::kUsage);
  }
  // PCL's readers print their own complaints; ours are clearer and come as one line.
  pcl::console::setVerbosityLevel(verbose ? pcl::console::L_INFO : pcl::console::L_ALWAYS);
  try {
    if (plan->parsed()) spacecurve::tools::runPlan(plan_options);
    if (fit->parsed()) spacecurve::tools::runFitCylinder(fit_options);
  } catch (const spacecurve::Error& e) {
    std::cerr << spacecurve::tools::errorLine(e, plan->parsed() ? plan_options.input : fit_options.input) << "\n";
    return static_cast<int>(e.exitCode());
  } catch (const std::exception& e) {
    std::cerr << "spacecurve: internal error: " << e.what() << "; expected no such error (please report it)\n";
    return static_cast<int>(ExitCode::kInternal);
  }
  return static_cast<int>(ExitCode::kOk);
}
