#include "plan_command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <list>
#include <optional>

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "option_checks.h"
#include "progress_options.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "spacecurve/common/number_format.h"
#include "spacecurve/common/progress_bar.h"
#include "spacecurve/io/atomic_file.h"
#include "spacecurve/io/point_reader.h"
#include "spacecurve/io/signal_cleanup.h"
#include "spacecurve/planner/report_json.h"
#include "spacecurve/writers/pose_writer.h"
#include "standard_output.h"
#include "surface_fit_options.h"
#include "text_lists.h"

namespace spacecurve::tools {
namespace {

// --smoothing: auto is handled by the caller; otherwise a finite distance >= 0.
double parseSmoothing(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) || value < 0.0)
    throw ConfigError("--smoothing " + echoed(text) + ": expected auto, 0 or a finite distance >= 0");
  return value;
}

// --smoothing: auto, or a length as every other length option (lengthValue's checks and message).
CLI::Validator smoothingValue() {
  const CLI::Validator length = lengthValue();
  return CLI::Validator(
      [length](std::string& text) -> std::string {
        if (text == "auto") return {};
        std::string message = length(text);
        const std::string expected = "; expected a number";
        if (const auto at = message.find(expected); at != std::string::npos)
          message.replace(at, expected.size(), "; expected auto or a number");
        return message;
      },
      "auto or a length", kCheckedValue);
}

// The worst `kNamed` of the segments `keep` selects, by `worst` (largest first), and the count beyond.
template <class Keep, class Worst, class Name>
std::string worstSegments(const planner::PlanReport& r, Keep keep, Worst worst, Name name,
                          std::size_t& count) {
  constexpr std::size_t kNamed = 3;
  std::vector<std::size_t> listed;
  for (std::size_t i = 0; i < r.adequacy.segments.size(); ++i)
    if (keep(r.adequacy.segments[i])) listed.push_back(i);
  std::stable_sort(listed.begin(), listed.end(), [&](std::size_t a, std::size_t b) {
    return worst(r.adequacy.segments[a]) > worst(r.adequacy.segments[b]);
  });
  std::string list;
  for (std::size_t k = 0; k < listed.size() && k < kNamed; ++k)
    list += (k == 0 ? "" : ", ") + name(listed[k]);
  if (listed.size() > kNamed)
    list += fmt::format(", and {} more in the report's adequacy", listed.size() - kNamed);
  count = listed.size();
  return list;
}

// A cylinder past the targets' extent, weak closure evidence, the target intervals where a target is missing
// and those whose tangent may be off (worst first, at most 3 named): one warning line each.
std::string evidenceWarnings(const planner::PlanReport& r, const Points3& targets,
                             const std::string& closed) {
  std::string out;
  if (r.cylinder && r.cylinder_wide_radius)
    out += fmt::format(
        "spacecurve plan: warning: the cylinder's radius ({:.4g}) is past the targets' extent: targets on a "
        "short arc may lie on other cylinders too; check its axis in the report, or give --radius-max or "
        "--surface-cloud\n",
        r.cylinder->radius);
  if (r.order == planner::OrderMethod::kGeneral && r.closure.weak && closed == "auto")
    out += fmt::format(
        "spacecurve plan: warning: the closure evidence is weak ({}); --closed yes or no decides\n",
        r.closure.reason);
  if (targets.empty()) return out;
  const auto& segments = r.adequacy.segments;
  std::size_t count = 0;
  if (r.adequacy.flagged > 0) {
    const std::string list = worstSegments(
        r, [](const curves::SegmentAdequacy& a) { return a.flagged; },
        [](const curves::SegmentAdequacy& a) { return a.estimate; },
        [&](std::size_t i) {
          const std::size_t j = (i + 1) % targets.size();
          const Eigen::Vector3d mid = 0.5 * (targets[i] + targets[j]);
          return fmt::format(
              "add a target between targets {} and {} (near {:.4g}, {:.4g}, {:.4g}; the path may be {:.3g} "
              "off)",
              i, j, mid.x(), mid.y(), mid.z(), segments[i].estimate);
        },
        count);
    out += fmt::format(
        "spacecurve plan: warning: {} of {} target intervals may be farther than {:.3g} from the real "
        "curve: {}\n",
        count, segments.size(), r.adequacy.tolerance, list);
  }
  if (r.adequacy.tangent_flagged > 0) {
    const std::string list = worstSegments(
        r, [](const curves::SegmentAdequacy& a) { return a.tangent_flagged; },
        [](const curves::SegmentAdequacy& a) { return a.tangent_deg; },
        [&](std::size_t i) {
          return fmt::format("between targets {} and {} (up to {:.3g} degrees)", i, (i + 1) % targets.size(),
                             segments[i].tangent_deg);
        },
        count);
    // More targets there narrow the gaps the sampling part comes from and, smoothed, average the noise out;
    // an interpolated path keeps its targets' noise, which --smoothing auto averages.
    const std::string remedy =
        std::string("more targets there help") +
        (r.smoothing_lambda > 0.0 ? "" : "; the path interpolates them: --smoothing auto averages the noise");
    out += fmt::format(
        "spacecurve plan: warning: {} of {} target intervals may have the tangent more than {:.3g} degrees "
        "off the real curve's (targets' noise {:.3g}; {}): {}\n",
        count, segments.size(), r.adequacy.max_tangent_error_deg, r.noise.sigma, remedy, list);
  }
  return out;
}

// --closed to --largest-curve: how the targets are cleaned and ordered.
void addTargetOptions(CLI::App* cmd, PlanOptions& o) {
  cmd->add_option("--closed", o.closed, "Whether the curve closes: auto, yes, no")
      ->check(CLI::IsMember({"auto", "yes", "no"}))
      ->capture_default_str();
  cmd->add_option("--parameterization", o.parameterization,
                  "Spline parameter: chord (robust default), centripetal (paper default, cscvn), uniform")
      ->check(CLI::IsMember({"centripetal", "chord", "uniform"}));
  cmd->add_option("--merge-radius", o.config.duplicates.radius,
                  "Merge points closer than this (input units); 0 = 0.2 x target spacing")
      ->check(lengthValue())
      ->capture_default_str();
  cmd->add_option(
         "--dense-points", o.config.dense_points,
         "More points than this kept after outlier removal: thin to one target per grid cell (0: never)")
      ->check(integerIn(0, std::int64_t{1} << 40))
      ->capture_default_str();
  cmd->add_option(
         "--thin-cell", o.config.thinning.cell,
         "Dense input: grid cell edge (input units); 0 = the finest with at most 50,000 occupied cells")
      ->check(lengthValue())
      ->capture_default_str();
  cmd->add_option("--outlier-sigmas", o.config.outliers.max_sigmas,
                  "--method paper: radial outlier cut in robust sigmas (1.4826 MAD)")
      ->check(realIn(0.0, 1e6, true))
      ->capture_default_str();
  cmd->add_option("--columns", o.columns,
                  "Text fields of x,y,z: names (nx,ny,nz) or 0-based indices (3,4,5)");
  cmd->add_option("--order", o.order,
                  "general: along the curve (robust default); angle: about the axis (paper default)")
      ->check(CLI::IsMember({"general", "angle"}));
  cmd->add_flag("--largest-curve", o.config.largest_curve, "Several separate curves: plan the largest");
  cmd->add_flag(
      "--allow-sharp-turns", o.config.allow_sharp_turns,
      "Plan a path whose frames turn more than 90 deg between neighbouring poses, or that bends tighter "
      "than 1/20 of the target spacing (listed in the report's sharp_turns); else such a plan fails");
}

// --smoothing to --max-surface-distance: the spline, the sampling and the frames.
void addPathOptions(CLI::App* cmd, PlanOptions& o) {
  cmd->add_option(
         "--smoothing", o.smoothing,
         "auto: smooth for the targets' estimated noise (robust default); 0: interpolate exactly (paper "
         "default); E: smoothing spline within E of every target (dense samples)")
      ->check(smoothingValue());
  cmd->add_option(
         "--end-condition", o.end_condition,
         "Open curves: not-a-knot (robust default, error O(h^4) at the ends) or natural (paper, cscvn)")
      ->check(CLI::IsMember({"not-a-knot", "natural"}));
  cmd->add_option(
         "--max-gap", o.config.max_gap,
         "A gap longer than this separates curves, no shorter one does (input units; default: from the "
         "gaps' own distribution and the ends' directions)")
      ->check(lengthValue());
  cmd->add_option(
         "--tolerance", o.config.tolerance,
         "Report target intervals where the path may be farther than this from the real curve (input "
         "units; default: the larger of 3 noise sigmas and 0.1)")
      ->check(lengthValue());
  cmd->add_option("--max-tangent-error", o.config.max_tangent_error_deg,
                  "Report target intervals where the tangent may be more than this off the real curve's "
                  "(degrees, default 3; from the targets' noise and the smoothing's cut)")
      ->check(realIn(0.01, 89.0));
  cmd->add_option("--step", o.config.sampling.step, "No two poses farther apart along the curve than this")
      ->check(lengthValue());
  cmd->add_option("--chord-tolerance", o.config.sampling.chord_tolerance,
                  "No chord between poses strays farther than this from the curve")
      ->check(lengthValue());
  cmd->add_option("--max-angle", o.config.max_angle_deg, "Consecutive frames turn by at most this, degrees")
      ->check(realIn(0.0, 179.0));
  cmd->add_option("--tangent", o.tangent,
                  "analytic: spline derivative (robust default); difference: eq. 1-2 (paper)")
      ->check(CLI::IsMember({"analytic", "difference"}));
  cmd->add_option("--normal", o.normal,
                  "z-axis: eq. 3; cylinder: radial from the recovered axis; surface: from --surface-cloud")
      ->check(CLI::IsMember({"z-axis", "cylinder", "surface"}));
  cmd->add_option("--surface-cloud", o.surface_cloud,
                  "Dense scan of the workpiece (implies --normal surface)");
  cmd->add_option("--viewpoint", o.viewpoint,
                  "x,y,z: surface normals point towards it (default: the scan's PCD VIEWPOINT)");
  cmd->add_flag("--project-to-surface", o.config.project_to_surface,
                "Move each pose onto the fitted surface");
  cmd->add_option("--max-surface-distance", o.config.surface_normals.max_distance,
                  "A pose farther than this from the scan is an error; 0 = 2% of the scan's diagonal")
      ->check(lengthValue());
}

}  // namespace

CLI::App* addPlanCommand(CLI::App& app, PlanOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan tool poses T = [k m b p] along the curve through target points");
  cmd->footer(
      "Examples:\n"
      "  spacecurve plan samples/seed_table1.tsv -o poses.csv --report report.json\n"
      "  spacecurve plan samples/seed_table1.tsv --method paper -o poses.csv --report report.json\n"
      "  spacecurve plan --config plan.yaml   (any option below from a YAML map, e.g. 'subdivisions: 20';\n"
      "                                        the command line overrides the file)\n"
      "Output columns: index,segment,u,s,x,y,z,kx,ky,kz,mx,my,mz,bx,by,bz,qw,qx,qy,qz");
  cmd->add_option("input", o.input, "Target points: .csv .txt .tsv .xyz .pcd .ply")->required();
  cmd->add_option("-o,--output", o.output, "Pose CSV to write (default: standard output)");
  cmd->add_option("--report", o.report, "JSON report of what each stage did");
  cmd->add_option("--method", o.method,
                  "robust: recover the cylinder axis; paper: the seed paper's method (z axis, eq. 1-5)")
      ->check(CLI::IsMember({"robust", "paper"}))
      ->capture_default_str();
  cmd->add_option("--subdivisions", o.config.sampling.subdivisions,
                  "At least this many parts between targets")
      ->check(integerIn(1, 100000))
      ->capture_default_str();
  addTargetOptions(cmd, o);
  addPathOptions(cmd, o);
  addCylinderOptions(cmd, o.cylinder);
  addExportOptions(cmd, o.exports);
  addClearanceOptions(cmd, o.clearance);
  addRobotOptions(cmd, o.robot);
  addPlanPngOptions(cmd, o.png);
  addQuietFlag(cmd, o.quiet);
  addSurfaceFitOption(cmd, o.config.surface_normals);
  return cmd;
}

// Every option checked and every output path tried before any work, so that a bad value costs nothing
// and leaves nothing.
void checkPlanOptions(PlanOptions& o) {
  o.config.method = planner::parseMethod(o.method);
  o.config.closure = curves::parseClosure(o.closed);
  if (!o.parameterization.empty())
    o.config.parameterization = curves::parseParameterization(o.parameterization);
  if (!o.order.empty()) o.config.order = planner::parseOrderMethod(o.order);
  if (!o.tangent.empty()) o.config.tangent = poses::parseTangentMethod(o.tangent);
  if (!o.normal.empty()) o.config.normal = planner::parseNormalKind(o.normal);
  if (o.smoothing == "auto")
    o.config.smoothing = curves::kAutoSmoothing;
  else if (!o.smoothing.empty())
    o.config.smoothing = parseSmoothing(o.smoothing);
  if (!o.end_condition.empty()) o.config.end_condition = curves::parseEndCondition(o.end_condition);
  if (!o.viewpoint.empty()) o.config.surface_normals.viewpoint = parseVector(o.viewpoint, "--viewpoint");
  finishCylinderOptions(o.cylinder);
  o.config.cylinder = o.cylinder.config;
  // The scan is read below; until then a placeholder stands for it, so that validation sees the choice.
  if (!o.surface_cloud.empty()) o.config.surface = std::make_shared<const Points3>();
  o.config.validate();
  prepareRobotOptions(o.robot, o.exports);
  finishExportOptions(o.exports, o.output, o.input, o.command_line);
  o.config.approach_retract = o.exports.approach_retract;
  o.config.loop_closing = o.exports.loop_closing;  // the planner's tool path and timing stages
  o.config.timing = o.exports.timing;
  // --robot with a data format: the search turns the tool about its axis, the pose file keeps the frames.
  o.config.free_tool_axis = o.exports.free_tool_axis && writers::isRobotProgram(o.exports.config.format);
  o.config.num_threads = o.cylinder.config.num_threads;  // --threads: every stage's
  if (!o.output.empty()) io::checkOutputPath(o.output, {o.input, o.surface_cloud});
  if (!o.report.empty()) io::checkOutputPath(o.report, {o.input, o.surface_cloud});
  if (!o.output.empty() && !o.report.empty() && io::sameFile(o.output, o.report))
    throw OutputError(shownPath(o.report) + ": --report is the same file as --output; expected two files");
  checkClearanceOptions(o.clearance, {o.input, o.surface_cloud}, {o.output, o.report});
  finishRobotOptions(o.robot, o.exports, {o.input, o.surface_cloud});
  o.config.robot = o.robot.config;
  const std::pair<std::string, const char*> others[] = {{o.output, "--output"},
                                                        {o.report, "--report"},
                                                        {o.png.png, "--png"},
                                                        {o.clearance.octomap_out, "--octomap-out"}};
  for (const auto& [other, flag] : others)
    if (!o.robot.joints.empty() && !other.empty() && io::sameFile(o.robot.joints, other))
      throw OutputError(shownPath(o.robot.joints) + ": --joints is the same file as " + flag +
                        "; expected another file");
  checkPlanPng(o.png, {o.input, o.surface_cloud}, {o.output, o.report});
}

namespace {

// The planned poses (rows of result.poses) the robot cannot reach: the tool path's path rows in order.
std::vector<std::size_t> unreachablePlannedPoses(const planner::PlanResult& result) {
  std::vector<std::size_t> out;
  if (!result.report.robot) return out;
  std::size_t planned = 0;
  for (std::size_t i = 0; i < result.path.kinds.size(); ++i) {
    if (result.path.kinds[i] != poses::MoveKind::kPath) continue;
    if (result.report.robot->path.reach[i] != robot::Reach::kReachable) out.push_back(planned);
    ++planned;
  }
  return out;
}

void writeReport(io::AtomicFile& file, const planner::PlanReport& report,
                 const nlohmann::ordered_json& effective_config) {
  nlohmann::ordered_json j = planner::reportJson(report);
  if (!effective_config.is_null())
    j["config"] = effective_config;  // the options in force, as given, read or defaulted
  file.stream() << j.dump(2) << "\n";
}

// Every file written and synced, standard output written and flushed, the picture drawn, and only then
// the files published, together (a signal meanwhile leaves all of them or none): any failure before
// the last step leaves no file changed.
void writeOutputs(PlanOptions& o, const planner::PlanResult& result) {
  if (result.report.robot && o.robot.config)  // the joint move onto the first pose: the path's configuration
    o.exports.config.first_configuration =
        firstPoseConfiguration(*o.robot.config->model, *result.report.robot);
  std::list<io::AtomicFile> pose_files;  // the pose file, or a program's files (--max-lines: its parts too)
  std::optional<io::AtomicFile> report, octomap, joints;
  if (!o.output.empty()) {
    if (writers::isRobotProgram(o.exports.config.format)) {
      for (const writers::ProgramFile& f : writers::programFiles(result.path, o.exports.config)) {
        const std::string path = f.name.empty() ? o.output : writers::partFilePath(o.output, f.name);
        if (!f.name.empty()) io::checkOutputPath(path, {o.input, o.surface_cloud, o.report});
        pose_files.emplace_back(path).stream() << f.text;
      }
    } else {
      writers::writePoses(pose_files.emplace_back(o.output).stream(), result.path, o.exports.config);
    }
  }
  if (!o.report.empty()) {
    report.emplace(o.report);
    writeReport(*report, result.report, o.effective_config);
  }
  startOctomapOutput(o.clearance, o.config, octomap);
  if (!o.robot.joints.empty() && result.report.robot) {
    joints.emplace(o.robot.joints);
    writeJointCsv(joints->stream(), *result.report.robot, result.path);
  }
  for (io::AtomicFile& file : pose_files) file.finish();
  for (auto* file : {&report, &octomap, &joints})
    if (*file) (*file)->finish();
  if (o.output.empty()) {
    writers::writePoses(std::cout, result.path, o.exports.config);
    flushStandardOutput();
  }
  std::vector<std::size_t> flagged;
  for (std::size_t i = 0; i < result.report.adequacy.segments.size(); ++i)
    if (result.report.adequacy.segments[i].flagged) flagged.push_back(i);
  writePlanPng(o.png, o.input, o.columns, result.poses, flagged, unreachablePlannedPoses(result));
  const io::PublishGuard together;
  for (io::AtomicFile& file : pose_files) file.commit();
  for (auto* file : {&report, &octomap, &joints})
    if (*file) (*file)->commit();
}

void printSummary(const PlanOptions& o, const planner::PlanResult& result) {
  const planner::PlanReport& r = result.report;
  const std::size_t other_curves = r.curve_dropped - r.stray_targets;
  const std::string removed =
      (!r.spikes.empty() ? fmt::format(", {} target(s) off the curve removed", r.spikes.size())
                         : std::string()) +
      (r.stray_targets > 0 ? fmt::format(", {} stray target(s) apart from the curve dropped", r.stray_targets)
                           : std::string()) +
      (other_curves > 0 ? fmt::format(", {} target(s) of {} smaller curve(s) dropped", other_curves,
                                      r.curve_sizes.size() - 1)
                        : std::string());
  const std::string cleaning =
      r.thinning ? fmt::format("thinned to {} targets (cell {:.4g}; {} stray point(s) dropped)", r.targets,
                               r.thinning->cell, r.thinning->dropped_points) +
                       removed
                 : fmt::format("{} duplicate(s) merged (radius {:.4g}), {} targets", r.duplicates.merged,
                               r.duplicates.radius, r.targets) +
                       removed;
  const std::string dropped = r.nan_dropped > 0 ? fmt::format(" ({} non-finite dropped)", r.nan_dropped) : "";
  std::cerr << fmt::format(
      "spacecurve plan: {} points read{}, {} outlier(s) removed, {}, {}, {} poses -> {}{}; largest tangent "
      "correction "
      "{:.4g} deg\n",
      r.points_read, dropped, r.outliers.removed, cleaning, r.closed ? "closed" : "open", r.poses,
      o.output.empty() ? "stdout" : o.output, o.report.empty() ? "" : "; report -> " + o.report,
      r.max_tangent_correction_deg);
  if (const std::string line = exportSummary(o.exports, result.path, result.report.timing, o.output,
                                             result.report.fixed_axis_max_orientation_rate);
      !line.empty())
    std::cerr << line << "\n";
  if (o.exports.overlap > 0.0 && !r.loop_closed)
    std::cerr << "spacecurve plan: warning: --overlap: the curve is open; the path ends at its last pose\n";
  std::cerr << clearanceSummary(r);
  if (r.robot) std::cerr << robotSummary(*r.robot);
  std::cerr << evidenceWarnings(r, result.targets, o.closed);
}

// The target points and, with --surface-cloud, the scan (its PCD VIEWPOINT unless --viewpoint).
io::PointSet readInputs(PlanOptions& o, ProgressBar& bar) {
  io::ReadOptions read_options;
  read_options.columns = splitCommas(o.columns);
  read_options.progress = bar.hook();
  io::PointSet input = io::readPoints(o.input, read_options);
  std::vector<std::size_t>().swap(input.group);  // the planner needs only group_count: 8 bytes a point less
  if (!o.surface_cloud.empty()) {
    io::PointSet scan = io::readPoints(o.surface_cloud);
    if (!o.config.surface_normals.viewpoint && scan.viewpoint)
      o.config.surface_normals.viewpoint = scan.viewpoint;
    o.config.surface = std::make_shared<const Points3>(std::move(scan.points));
  }
  return input;
}

}  // namespace

// Options parsed into the config, the library's plan (tool path, timing and clearance included), the outputs.
void runPlan(PlanOptions& o) {
  checkPlanOptions(o);
  ProgressBar bar(std::cerr, progressWanted(o.quiet, STDERR_FILENO));
  o.config.progress = bar.hook();
  const io::PointSet input = readInputs(o, bar);
  loadClearanceScene(o.clearance, o.config);
  o.config.validate();
  const planner::PlanResult result = planner::plan(input, o.config);
  bar.finish();
  if (result.report.robot) requireReachable(o.robot, *result.report.robot);  // before any file is written
  writeOutputs(o, result);
  if (!o.quiet) printSummary(o, result);  // --quiet: no summary (errors are still printed)
}

}  // namespace spacecurve::tools
