#pragma once
// `spacecurve convert IN OUT`: point files between csv/txt/tsv/xyz, pcd and ply, keeping the fields both hold.

#include <string>

#include <CLI/CLI.hpp>

namespace spacecurve::tools {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string pcd_format = "binary";
  std::string ply_format = "binary";
  std::string columns;
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* addConvertCommand(CLI::App& app, ConvertOptions& options);

/// Runs it; throws spacecurve::Error on failure (nothing is written then).
void runConvert(const ConvertOptions& options);

}  // namespace spacecurve::tools
