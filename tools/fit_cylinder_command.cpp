#include "fit_cylinder_command.h"

#include <iostream>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "option_checks.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "spacecurve/io/atomic_file.h"
#include "spacecurve/io/point_reader.h"
#include "spacecurve/planner/report_json.h"
#include "standard_output.h"
#include "text_lists.h"

namespace spacecurve::tools {
namespace {

constexpr std::size_t kAllCylinders = 100;  // --all: at most this many

nlohmann::ordered_json vec(const Eigen::Vector3d& v) { return planner::vectorJson(v); }

// "auto" (fitting::PlaneRemovalConfig::automatic) or a count: up to N planes of 20 % of the points each.
void parsePlanes(FitCylinderOptions& o) {
  const double threshold = o.planes.distance_threshold;
  if (o.remove_planes == "auto") {
    o.planes = fitting::PlaneRemovalConfig::automatic();
  } else {
    std::size_t used = 0;
    int n = -1;
    try {
      n = std::stoi(o.remove_planes, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != o.remove_planes.size() || n < 0 || n > 10)
      throw ConfigError("--remove-planes: " + echoed(o.remove_planes) +
                        " is not auto or a count; expected auto or 0-10");
    o.planes = fitting::PlaneRemovalConfig{};
    o.planes.max_planes = n;
  }
  o.planes.distance_threshold = threshold;
}

nlohmann::ordered_json cylinderEntry(const fitting::CylinderFitResult& fit, bool given_threshold) {
  nlohmann::ordered_json j = planner::cylinderJson(fit.model);
  j["threshold_source"] = given_threshold ? "given" : fit.used_normals ? "patch" : "inliers";
  j["planar_arc"] = fit.planar_arc;
  j["wide_radius"] = fit.wide_radius;
  if (fit.used_normals) {
    j["patch_points"] = fit.patch_points;
    j["coverage_deg"] = fit.coverage_deg;
    j["normal_deviation_deg"] = fit.normal_deviation_deg;
  }
  return j;
}

std::string cylinderText(const fitting::CylinderModel& m, std::size_t fitted) {
  return fmt::format(
      "axis point     {:.9g} {:.9g} {:.9g}\naxis direction {:.9g} {:.9g} {:.9g}\nradius         {:.9g}\n"
      "inliers        {} of {} (threshold {:.4g}, rms {:.4g})\ntilt from z    {:.4f} deg, offset {:.6g}\n",
      m.axis.point.x(), m.axis.point.y(), m.axis.point.z(), m.axis.direction.x(), m.axis.direction.y(),
      m.axis.direction.z(), m.radius, m.inliers, fitted, m.threshold, m.rms,
      fitting::tiltFromZDegrees(m.axis), fitting::offsetFromZ(m.axis));
}

// Per input point: 0, or the 1-based rank of the cylinder it is an inlier of.
std::vector<std::size_t> labelsOf(const std::vector<fitting::CylinderFitResult>& fits, std::size_t n,
                                  const std::vector<std::size_t>* kept) {
  std::vector<std::size_t> label(n, 0);
  for (std::size_t k = 0; k < fits.size(); ++k)
    for (const std::size_t i : fits[k].inliers) label[kept ? (*kept)[i] : i] = k + 1;
  return label;
}

std::string labelsText(const io::PointSet& input, const std::vector<std::size_t>& label, bool cloud) {
  std::string out = cloud ? "x,y,z,cylinder\n" : "index,cylinder\n";
  for (std::size_t i = 0; i < label.size(); ++i) {
    if (cloud) {
      const Eigen::Vector3d& p = input.points[i];
      out += fmt::format("{},{},{},{}\n", p.x(), p.y(), p.z(), label[i]);
    } else if (label[i] > 0) {
      out += fmt::format("{},{}\n", i, label[i]);
    }
  }
  return out;
}

// The fit as one JSON object: the cylinder (or a list under "cylinders"), the points read and fitted, the
// planes removed, the hypotheses drawn, the seed.
nlohmann::ordered_json fitJson(const FitCylinderOptions& o, const io::PointSet& input, std::size_t fitted,
                               const fitting::PlaneRemovalResult& planes,
                               const std::vector<fitting::CylinderFitResult>& fits, bool all) {
  const fitting::CylinderFitConfig& config = o.cylinder.config;
  nlohmann::ordered_json j;
  if (all) {
    j["cylinders"] = nlohmann::ordered_json::array();
    for (const auto& f : fits) j["cylinders"].push_back(cylinderEntry(f, config.distance_threshold > 0));
  } else {
    j = cylinderEntry(fits.front(), config.distance_threshold > 0);
  }
  j["points"] = input.points.size();
  j["nan_dropped"] = input.nan_dropped;
  j["points_fitted"] = fitted;
  j["plane_removal"] = o.remove_planes;
  j["planes_removed"] = nlohmann::ordered_json::array();
  for (const auto& p : planes.planes)
    j["planes_removed"].push_back({{"normal", vec(p.normal)}, {"offset", p.offset}, {"inliers", p.inliers}});
  j["viewpoint"] =
      config.viewpoint ? nlohmann::ordered_json(vec(*config.viewpoint)) : nlohmann::ordered_json();
  j["hypotheses"] = fits.front().hypotheses;
  j["seed"] = config.seed;
  return j;
}

// The fit as text: each cylinder (numbered with --all), then the non-finite points dropped.
std::string fitText(const std::vector<fitting::CylinderFitResult>& fits, bool all, std::size_t fitted,
                    std::size_t nan_dropped) {
  std::string text;
  for (std::size_t k = 0; k < fits.size(); ++k)
    text += (all ? fmt::format("cylinder {}\n", k + 1) : "") + cylinderText(fits[k].model, fitted);
  if (nan_dropped > 0) text += fmt::format("non-finite     {} point(s) dropped\n", nan_dropped);
  return text;
}

// `text` into the file `output` (whole or not at all), or to standard output when there is none.
void writeText(const std::string& output, const std::string& text) {
  if (output.empty()) {
    std::cout << text;
    flushStandardOutput();
  } else {
    io::AtomicFile file(output);
    file.stream() << text;
    file.commit();
  }
}

// --viewpoint: "auto" (the file's sensor origin: a PCD's VIEWPOINT, or the origin of an organized PCD,
// PCL's default sensor origin; PCL's PLY reader returns no camera, so a PLY gets none), "none", or x,y,z.
std::optional<Eigen::Vector3d> viewpointOf(const std::string& text, const io::PointSet& input) {
  if (text == "none") return std::nullopt;
  if (text != "auto") return parseVector(text, "--viewpoint");
  if (input.viewpoint) return input.viewpoint;
  const std::string& f = input.source;
  const bool pcd =
      f.size() >= 4 && (f.compare(f.size() - 4, 4, ".pcd") == 0 || f.compare(f.size() - 4, 4, ".PCD") == 0);
  if (input.organized && pcd) return Eigen::Vector3d::Zero();
  return std::nullopt;
}

}  // namespace

CLI::App* addFitCylinderCommand(CLI::App& app, FitCylinderOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("fit-cylinder", "Recover a cylinder (axis, radius) with RANSAC + least squares");
  cmd->footer(
      "Examples:\n"
      "  spacecurve fit-cylinder samples/seed_table1.tsv --json\n"
      "  spacecurve fit-cylinder table_scene_mug_stereo_textured.pcd --radius-min 0.02 --radius-max 0.08 "
      "--json\n"
      "  spacecurve fit-cylinder scene.pcd --all --radius-max 0.1 -o labels.csv --write labels\n"
      "The mug scan is PCL's tutorial scene: test/table_scene_mug_stereo_textured.pcd in "
      "PointCloudLibrary/pcl.");
  cmd->add_option("input", o.input, "Points: .csv .txt .tsv .xyz .pcd .ply")->required();
  cmd->add_flag("--json", o.json, "Print the model as one JSON object");
  cmd->add_option("-o,--output", o.output,
                  "Write the result (see --write) to this file instead of standard output");
  cmd->add_option("--write", o.write,
                  "What -o holds: json (the model(s)), indices (index,cylinder of every inlier), labels "
                  "(x,y,z,cylinder "
                  "of every point, 0 = none)")
      ->check(CLI::IsMember({"json", "indices", "labels"}))
      ->capture_default_str();
  cmd->add_flag("--all", o.all, "Every cylinder found, best first (a JSON list under \"cylinders\")");
  cmd->add_option("--max-cylinders", o.max_cylinders, "Up to N cylinders, best first (implies --all)")
      ->check(integerIn(1, 1000));
  addCylinderOptions(cmd, o.cylinder);
  cmd->add_option("--remove-planes", o.remove_planes,
                  "auto: remove up to 2 planes (a table, a wall) that each hold 30% of the points of a scan "
                  "(5000 points "
                  "or more); N: up to N planes of 20% each; 0: none")
      ->check(nonEmpty("--remove-planes"))
      ->capture_default_str();
  cmd->add_option("--plane-threshold", o.planes.distance_threshold,
                  "Plane inlier distance; 0 = 0.5% of the diagonal")
      ->check(lengthValue());
  cmd->add_option(
         "--viewpoint", o.viewpoint,
         "Where the scan was taken from, x,y,z: a cylinder's side facing away from it (a cup's inside) "
         "is not its surface; auto: a PCD's VIEWPOINT, or the origin of an organized PCD; none")
      ->capture_default_str();
  cmd->add_option("--columns", o.columns, "Text fields of x,y,z: names or 0-based indices");
  return cmd;
}

void runFitCylinder(FitCylinderOptions& o) {
  finishCylinderOptions(o.cylinder);
  parsePlanes(o);
  if (o.write != "json" && o.output.empty()) throw ConfigError("--write " + o.write + ": needs -o FILE");
  if (!o.output.empty()) io::checkOutputPath(o.output, {o.input});
  if (o.viewpoint != "auto" && o.viewpoint != "none")
    parseVector(o.viewpoint, "--viewpoint");  // before reading
  io::ReadOptions read_options;
  if (!o.columns.empty()) read_options.columns = splitCommas(o.columns);
  const io::PointSet input = io::readPoints(o.input, read_options);
  fitting::CylinderFitConfig& config = o.cylinder.config;
  config.viewpoint = viewpointOf(o.viewpoint, input);

  o.planes.seed = config.seed;
  o.planes.num_threads = config.num_threads;
  // Without plane removal the input is fitted in place: no index list, no copy (10^7 points are 240 MB).
  const fitting::PlaneRemovalResult planes = fitting::removeDominantPlanes(input.points, o.planes);
  const bool removed = !planes.planes.empty();
  Points3 kept;
  if (removed) {
    kept.reserve(planes.kept.size());
    for (const std::size_t i : planes.kept) kept.push_back(input.points[i]);
  }
  const Points3& fitted = removed ? kept : input.points;
  const bool all = o.all || o.max_cylinders > 0;
  const std::vector<fitting::CylinderFitResult> fits =
      all ? fitting::fitCylinders(fitted, nullptr, config,
                                  o.max_cylinders > 0 ? o.max_cylinders : kAllCylinders)
          : std::vector<fitting::CylinderFitResult>{fitting::fitCylinder(fitted, nullptr, config)};

  std::string text;
  if (o.write != "json")
    text = labelsText(input, labelsOf(fits, input.points.size(), removed ? &planes.kept : nullptr),
                      o.write == "labels");
  else if (o.json || !o.output.empty())
    text = fitJson(o, input, fitted.size(), planes, fits, all).dump(2) + "\n";
  else
    text = fitText(fits, all, fitted.size(), input.nan_dropped);
  writeText(o.output, text);
}

}  // namespace spacecurve::tools
