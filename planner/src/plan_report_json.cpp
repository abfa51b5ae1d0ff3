// The plan report as JSON (nlohmann::ordered_json keeps the keys in the order written here).
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "spacecurve/planner/planner.h"
#include "spacecurve/planner/report_json.h"

namespace spacecurve::planner {
namespace {
nlohmann::ordered_json vec(const Eigen::Vector3d& v) { return vectorJson(v); }

nlohmann::ordered_json finiteOrNull(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

// The clearance stage: colliding pose indices (0-based rows of the pose CSV) with their clearance, and the
// same poses as index ranges [first, last] for reading.
nlohmann::ordered_json clearanceJson(const PlanReport& r) {
  const clearance::ClearanceResult& c = *r.clearance;
  nlohmann::ordered_json j;
  j["scene"] = r.scene;
  if (r.scene_points > 0) j["scene_points"] = r.scene_points;
  j["resolution"] = c.resolution;
  j["occupied_cells"] = c.occupied_cells;
  j["tool_radius"] = c.tool_radius;
  j["tool_length"] = c.tool_length;
  j["contact_radius"] = c.contact_radius;
  j["definition"] =
      "tool: cylinder of tool_radius along b from p to p + tool_length b; colliding: an occupied cell "
      "centre inside it and farther than contact_radius from p; clearance: distance from that axis "
      "segment to the nearest such cell centre, null when more than tool_radius";
  j["checked_poses"] = c.poses;
  j["colliding"] = c.colliding.size();
  j["min_clearance"] = finiteOrNull(c.min_clearance);
  nlohmann::ordered_json ranges = nlohmann::ordered_json::array(), list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < c.colliding.size(); ++k) {
    const std::size_t i = c.colliding[k].index;
    if (k == 0 || c.colliding[k - 1].index + 1 != i) ranges.push_back({i, i});
    ranges.back()[1] = i;
    list.push_back({{"index", i}, {"clearance", finiteOrNull(c.colliding[k].clearance)}});
  }
  j["colliding_ranges"] = ranges;
  j["colliding_poses"] = list;
  return j;
}

// The dense path: counts, no per-point lists (a report listing millions of merged points is unusable).
nlohmann::ordered_json thinningJson(const ThinningReport& t, std::size_t merged) {
  nlohmann::ordered_json j;
  j["rule"] =
      "dense input: one target per occupied grid cell, the centroid of its points; cells with fewer than "
      "min_count points (min_fraction of the median cell) dropped as strays; separate curves under "
      "stray_curve_fraction of the largest dropped";
  j["points"] = t.points;
  j["cell"] = t.cell;
  j["cell_automatic"] = t.cell_automatic;
  if (t.cell_automatic) {
    j["max_cells"] = t.max_cells;
    j["min_cell_sigmas"] = t.min_cell_sigmas;
    j["cross_sigma"] = t.cross_sigma;
  }
  j["cells"] = t.cells;
  j["median_points_per_cell"] = t.median_count;
  j["min_fraction"] = t.min_fraction;
  j["min_count"] = t.min_count;
  j["dropped_cells"] = t.dropped_cells;
  j["dropped_points"] = t.dropped_points;
  j["merged"] = merged;
  j["stray_curve_fraction"] = t.stray_curve_fraction;
  return j;
}
nlohmann::ordered_json gapJson(const curves::Gap& g, bool kept) {
  nlohmann::ordered_json j;
  j["length"] = g.length;
  if (kept)
    j["between_targets"] = {g.before, g.after};  // positions in the travel order
  else
    j["between_points"] = {g.before, g.after};  // indices of the points given to the ordering
  j["from"] = vectorJson(g.from);
  j["to"] = vectorJson(g.to);
  if (!kept) {
    j["outlier_length"] = g.outlier_length;
    j["continuation_deg"] = g.continuation_deg;
  }
  return j;
}

nlohmann::ordered_json closureJson(const curves::ClosureEvidence& c) {
  nlohmann::ordered_json j;
  j["closed"] = c.closed;
  j["evidence"] = c.weak ? "weak" : "strong";
  j["reason"] = c.reason;
  j["closing_gap"] = c.closing_gap;
  j["outlier_gap"] = c.outlier_gap;
  j["largest_internal_gap"] = c.largest_internal;
  j["continuation_deg"] = c.continuation_deg;
  return j;
}

// Per target interval: the estimated largest distance of the path from the real curve (at most
// kMaxListedOutliers listed, the first by index; all counted).
nlohmann::ordered_json adequacyJson(const PlanReport& r) {
  nlohmann::ordered_json j;
  j["method"] =
      "leave-one-out: each target's distance to the spline through its neighbours without it, scaled "
      "to each adjoining interval by (interval / gap left)^3";
  j["tolerance"] = r.adequacy.tolerance;
  j["flagged"] = r.adequacy.flagged;
  double worst = 0.0;
  for (const auto& a : r.adequacy.segments) worst = std::max(worst, a.estimate);
  j["max_estimate"] = worst;
  j["tangent_method"] = r.adequacy.tangent_method;
  j["tangent_estimated"] = r.adequacy.tangent_estimated;
  j["max_tangent_error_deg"] = r.adequacy.max_tangent_error_deg;
  j["tangent_flagged"] = r.adequacy.tangent_flagged;
  double worst_tangent = 0.0;
  for (const auto& a : r.adequacy.segments) worst_tangent = std::max(worst_tangent, a.tangent_deg);
  j["max_tangent_estimate_deg"] = worst_tangent;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.adequacy.segments.size() && i < kMaxListedOutliers; ++i) {
    const curves::SegmentAdequacy& a = r.adequacy.segments[i];
    list.push_back({{"segment", i},
                    {"estimate", a.estimate},
                    {"flagged", a.flagged},
                    {"tangent_deg", a.tangent_deg},
                    {"tangent_flagged", a.tangent_flagged}});
  }
  if (r.adequacy.segments.size() > kMaxListedOutliers) j["listed"] = kMaxListedOutliers;
  j["segments"] = list;
  return j;
}
}  // namespace

nlohmann::ordered_json vectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json cylinderJson(const fitting::CylinderModel& c) {
  nlohmann::ordered_json j;
  j["axis_point"] = vectorJson(c.axis.point);
  j["axis_direction"] = vectorJson(c.axis.direction);
  j["radius"] = c.radius;
  j["inliers"] = c.inliers;
  j["rms"] = c.rms;
  j["threshold"] = c.threshold;
  j["tilt_from_z_deg"] = fitting::tiltFromZDegrees(c.axis);
  j["offset_from_z"] = fitting::offsetFromZ(c.axis);
  j["offset_from_z_at_xoy"] = fitting::offsetFromZAtXoy(c.axis);
  j["iterations"] = c.iterations;
  j["converged"] = c.converged;
  return j;
}

namespace {

// The fit stage: the rule and the points it removed.
nlohmann::ordered_json outliersJson(const PlanReport& r) {
  nlohmann::ordered_json outliers;
  if (r.method == Method::kPaper) {
    outliers["rule"] = "|radius - median| > max_sigmas * 1.4826 * MAD, radius about the axis";
    outliers["axis_point"] = vec(r.outliers.radial.axis.point);
    outliers["axis_direction"] = vec(r.outliers.radial.axis.direction);
    outliers["max_sigmas"] = r.outliers.radial.max_sigmas;
    outliers["median_radius"] = r.outliers.median_radius;
    outliers["sigma"] = r.outliers.sigma;
  } else {
    outliers["rule"] = r.cylinder
                           ? "|distance to the recovered cylinder| > threshold"
                           : "|distance to the scanned surface's local fit| > threshold (5 robust sigmas)";
  }
  outliers["threshold"] = r.outliers.threshold;
  outliers["removed"] = r.outliers.removed;
  if (r.outliers.points.size() < r.outliers.removed)
    outliers["listed"] = r.outliers.points.size();  // the first, by index
  outliers["points"] = nlohmann::ordered_json::array();
  for (const auto& o : r.outliers.points)
    outliers["points"].push_back(
        {{"index", o.index},
         {"point", vec(o.point)},
         {r.method == Method::kPaper ? "radius" : "distance",
          r.method == Method::kPaper ? o.deviation + r.outliers.median_radius : o.deviation},
         {"sigmas", o.sigmas}});
  return outliers;
}

// The fit and clean stages: cylinder, outliers, then the dense path's thinning or the duplicates merged.
void addFitAndClean(nlohmann::ordered_json& j, const PlanReport& r) {
  if (r.cylinder) {
    nlohmann::ordered_json cyl = cylinderJson(*r.cylinder);
    cyl["hypotheses"] = r.cylinder_hypotheses;
    cyl["wide_radius"] = r.cylinder_wide_radius;
    j["cylinder"] = cyl;
  }
  j["outliers"] = outliersJson(r);
  if (r.thinning) {
    j["thinning"] = thinningJson(*r.thinning, r.duplicates.merged);
    return;
  }
  nlohmann::ordered_json duplicates;
  duplicates["radius"] = r.duplicates.radius;
  duplicates["radius_automatic"] = r.duplicates.radius_automatic;
  if (r.duplicates.radius_automatic) duplicates["target_spacing"] = r.duplicates.target_spacing;
  duplicates["merged"] = r.duplicates.merged;
  duplicates["groups"] = r.duplicates.groups;
  j["duplicates"] = duplicates;
}

// The order stage: the general ordering's curves, spikes, closure and gaps.
void addGeneralOrder(nlohmann::ordered_json& j, const PlanReport& r) {
  j["curves_found"] = r.curve_sizes;
  j["targets_dropped"] = r.curve_dropped;
  j["stray_targets"] = r.stray_targets;
  nlohmann::ordered_json spikes = nlohmann::ordered_json::array();
  for (const auto& p : r.spikes) spikes.push_back(vectorJson(p));
  j["spikes"] = {{"rule",
                  "after ordering: a target where the path turns back by over 150 degrees, farther from "
                  "its neighbours' chord than that chord is long and than 5 noise sigmas"},
                 {"removed", r.spikes.size()},
                 {"points", spikes}};
  if (r.max_gap > 0.0) j["max_gap"] = r.max_gap;
  j["closure"] = closureJson(r.closure);
  nlohmann::ordered_json breaks = nlohmann::ordered_json::array(), gaps = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.breaks.size() && k < 10; ++k) breaks.push_back(gapJson(r.breaks[k], false));
  for (const auto& g : r.largest_gaps) gaps.push_back(gapJson(g, true));
  j["separating_gaps"] = breaks;
  j["largest_gaps"] = gaps;
}

// The spline stage: noise, settings, deviation from the targets, adequacy.
void addSpline(nlohmann::ordered_json& j, const PlanReport& r) {
  j["noise"] = {{"sigma", r.noise.sigma}, {"source", r.noise.source}};
  j["parameterization"] = curves::toString(r.parameterization);
  if (r.smoothing == curves::kAutoSmoothing)
    j["smoothing"] = "auto";
  else
    j["smoothing"] = r.smoothing;
  if (r.smoothing_lambda > 0.0) j["smoothing_lambda"] = r.smoothing_lambda;
  j["max_target_deviation"] = r.max_target_deviation;
  j["end_condition"] = r.closed ? "periodic" : curves::toString(r.end_condition);
  j["adequacy"] = adequacyJson(r);
}

// The sample, frames and report stages.
void addPoses(nlohmann::ordered_json& j, const PlanReport& r) {
  j["subdivisions"] = r.sampling.subdivisions;
  if (r.sampling.step > 0.0) j["step"] = r.sampling.step;
  if (r.sampling.chord_tolerance > 0.0) j["chord_tolerance"] = r.sampling.chord_tolerance;
  if (r.max_angle_deg > 0.0) j["max_angle_deg"] = r.max_angle_deg;
  j["poses"] = r.poses;
  j["arc_length"] = r.arc_length;
  j["max_chord_deviation"] = r.max_chord_deviation;
  j["min_radius_of_curvature"] = finiteOrNull(r.min_radius_of_curvature);
  j["max_frame_rotation_deg"] = r.max_frame_rotation_deg;
  j["median_frame_rotation_deg"] = r.median_frame_rotation_deg;
  if (r.sharp_turns.any()) {  // allowed (else the plan failed): where the path turns sharply
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& t : r.sharp_turns.turns)
      list.push_back({{"pose", t.pose},
                      {"between_targets", {t.segment, t.next_target}},
                      {"position", {t.position.x(), t.position.y(), t.position.z()}},
                      {"frame_turn_deg", t.frame_turn_deg},
                      {"radius_of_curvature", finiteOrNull(t.radius_of_curvature)}});
    j["sharp_turns"] = {{"count", r.sharp_turns.count}, {"listed", list}};
  }
  j["tangent"] = r.tangent;
  j["normal"] = r.normal;
  if (r.surface_ignored)
    j["surface_cloud_ignored"] = "a surface cloud was given, but the normal chosen is " + r.normal;
  if (r.normal == "surface") {
    j["surface_points"] = r.surface_points;
    j["max_projection"] = r.max_projection;
  }
  j["max_tangent_correction_deg"] = r.max_tangent_correction_deg;
  if (r.method == Method::kRobust && r.normal == "cylinder") {
    j["normal_vs_eq3_max_deg"] = r.max_normal_difference_deg;
    j["normal_vs_eq3_median_deg"] = r.median_normal_difference_deg;
  }
}

}  // namespace

// The timing stage: the profile, the orientation rate (deg/s) at the planned speed and after its limit, and
// where the limit slowed the path (pose indices of the path's rows).
nlohmann::ordered_json timingJson(const poses::TimingResult& t) {
  constexpr double kDeg = 180.0 / M_PI;
  nlohmann::ordered_json j;
  j["length"] = t.length;
  j["duration"] = t.duration;
  j["peak_speed"] = t.peak_speed;
  j["ramp_length"] = t.ramp_length;
  j["max_orientation_rate_deg_s"] = finiteOrNull(t.max_orientation_rate * kDeg);
  j["max_orientation_rate_pose"] = t.max_orientation_rate_pose;
  j["limited_orientation_rate_deg_s"] = t.limited_orientation_rate * kDeg;
  nlohmann::ordered_json slowed = nlohmann::ordered_json::array();
  for (const poses::SlowedStretch& s : t.slowed)
    slowed.push_back({{"first", s.first}, {"last", s.last}, {"added_time", s.added_time}});
  j["slowed"] = slowed;
  return j;
}

// The robot stage: reach, the unreachable stretches by reason (0-based rows of the pose CSV), the
// search's figures and, with a timing, the joint speeds and the moves they slowed.
nlohmann::ordered_json robotJson(const robot::RobotCheckResult& r) {
  const robot::JointPathResult& p = r.path;
  nlohmann::ordered_json j;
  j["robot"] = r.robot;
  j["poses"] = p.joints.size();
  j["reachable"] = p.reachable;
  j["reachable_share"] = p.reachableShare();
  nlohmann::ordered_json stretches = nlohmann::ordered_json::array();
  for (const robot::ReachStretch& s : p.unreachable)
    stretches.push_back({{"first", s.first}, {"last", s.last}, {"reason", robot::toString(s.reason)}});
  j["unreachable"] = stretches;
  j["min_manipulability"] = p.min_manipulability;
  j["min_manipulability_pose"] = p.min_manipulability_pose;
  j["min_wrist_angle_deg"] = p.min_wrist_angle * 180.0 / M_PI;
  j["configuration_changes"] = p.configuration_changes;
  j["configuration_change_poses"] = p.configuration_change_poses;
  j["joint_travel_deg"] = p.joint_travel * 180.0 / M_PI;
  j["candidates"] = p.candidates;
  if (r.timing) {
    const robot::JointTimingResult& t = *r.timing;
    j["max_joint_speed_share"] = finiteOrNull(t.max_joint_speed);
    j["max_joint_speed_joint"] = t.max_joint_speed_joint;
    j["max_joint_speed_pose"] = t.max_joint_speed_pose;
    nlohmann::ordered_json slowed = nlohmann::ordered_json::array();
    for (const auto& s : t.slowed)
      slowed.push_back({{"first", s.first}, {"last", s.last}, {"added_time", s.added_time}});
    j["slowed"] = slowed;
  }
  return j;
}

// The keys in the order of the stages; the names and their order are the report's contract.
nlohmann::ordered_json reportJson(const PlanReport& r) {
  nlohmann::ordered_json j;
  j["input"] = r.input;
  j["method"] = toString(r.method);
  j["points_read"] = r.points_read;
  j["groups"] = r.groups;
  j["nan_dropped"] = r.nan_dropped;
  addFitAndClean(j, r);
  j["targets"] = r.targets;
  j["closed"] = r.closed;
  if (r.loop_closed) j["loop_closed"] = true;  // the tool path returns onto its first pose
  j["largest_gap"] = r.largest_gap;
  j["median_step"] = r.median_step;
  j["order"] = toString(r.order);
  if (r.order == OrderMethod::kGeneral) addGeneralOrder(j, r);
  addSpline(j, r);
  addPoses(j, r);
  if (r.timing) {
    j["timing"] = timingJson(*r.timing);
    if (r.fixed_axis_max_orientation_rate)
      j["timing"]["fixed_axis_max_orientation_rate_deg_s"] =
          finiteOrNull(*r.fixed_axis_max_orientation_rate * 180.0 / M_PI);
  }
  if (r.robot) j["robot"] = robotJson(*r.robot);
  if (r.clearance) j["clearance"] = clearanceJson(r);
  return j;
}

std::string reportToJson(const PlanReport& report) { return reportJson(report).dump(2) + "\n"; }

}  // namespace spacecurve::planner
