#include "support/layout_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "spacecurve/common/error.h"

namespace spacecurve::test {

namespace {

const char* const kOutcomeNames[kLayoutOutcomes] = {"success", "separate curves", "closure wrong",
                                                    "backwards", "other error"};

double share(std::size_t part, std::size_t whole) {
  return whole == 0 ? 1.0 : static_cast<double>(part) / static_cast<double>(whole);
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

// The stretch of true arc length a target interval stands for: between its two targets' arc lengths the
// short way round (a closed curve), widened by half its length (at least 2) for a path that overshoots.
struct Window {
  double lo = 0.0, hi = 0.0;
};

Window segmentWindow(const CurveTruth& truth, double a, double b) {
  const double d = truth.wrap(b - a);
  const double margin = std::max(2.0, 0.5 * std::abs(d));
  return {a + std::min(0.0, d) - margin, a + std::max(0.0, d) + margin};
}

// The poses on the truth: each pose, and `densify` points of each straight move from it to the next, by
// the nearest point within its segment's window. Fills pose_s / pose_distance and the segments' distances.
void mapPoses(const CurveTruth& truth, const std::vector<poses::Pose>& poses,
              const std::vector<Window>& windows, bool closed_plan, int densify, LayoutEvaluation& e) {
  const std::size_t count = poses.size();
  const auto segmentOf = [&](std::size_t k) { return std::min(poses[k].segment, windows.size() - 1); };
  for (std::size_t k = 0; k < count; ++k) {
    const Window& w = windows[segmentOf(k)];
    const TruthNearest n = truth.nearest(poses[k].position(), w.lo, w.hi);
    e.pose_s.push_back(n.s);
    e.pose_distance.push_back(n.distance);
    SegmentMeasure& m = e.segments[segmentOf(k)];
    m.max_distance = std::max(m.max_distance, n.distance);
    if (k + 1 == count && !closed_plan) break;
    const Eigen::Vector3d a = poses[k].position(), b = poses[(k + 1) % count].position();
    for (int j = 1; j <= densify; ++j) {
      const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(j) / (densify + 1));
      m.max_distance = std::max(m.max_distance, truth.nearest(q, w.lo, w.hi).distance);
    }
  }
}

// +1 when the poses advance, all steps summed (cyclically for a closed plan), along increasing true arc
// length, else -1: a path may travel either way, and a stretch that goes back does not decide it.
int travelDirection(const CurveTruth& truth, const std::vector<double>& pose_s, bool closed_plan) {
  double advance = 0.0;
  const std::size_t count = pose_s.size();
  for (std::size_t k = 0; k + 1 < count + (closed_plan ? 1 : 0); ++k)
    advance += truth.wrap(pose_s[(k + 1) % count] - pose_s[k]);
  return advance < 0.0 ? -1 : 1;
}

// The largest retreat along the true curve: the largest drop of the poses' unwrapped true arc length (in
// the travel direction) below its running maximum, over the poses and, for a closed plan, back to the first.
// The first pose where it exceeds `tolerance` makes the layout's outcome kBackwards unless it already failed.
void checkAdvance(const CurveTruth& truth, const std::vector<poses::Pose>& poses, bool closed_plan,
                  double tolerance, LayoutEvaluation& e) {
  const std::size_t count = e.pose_s.size();
  double position = 0.0, peak = 0.0;
  std::size_t peak_pose = 0;
  for (std::size_t k = 0; k + 1 < count + (closed_plan ? 1 : 0); ++k) {
    const std::size_t next = (k + 1) % count;
    position += e.direction * truth.wrap(e.pose_s[next] - e.pose_s[k]);
    if (position > peak) {
      peak = position;
      peak_pose = next;
    }
    e.max_retreat = std::max(e.max_retreat, peak - position);
    if (peak - position <= tolerance || e.outcome != LayoutOutcome::kSuccess) continue;
    e.outcome = LayoutOutcome::kBackwards;
    e.backwards_pose = next;
    char text[200];
    std::snprintf(text, sizeof text,
                  "pose %zu (segment %zu) is %.3f back along the true curve from pose %zu (s %.3f -> %.3f)",
                  next, poses[next].segment, peak - position, peak_pose, e.pose_s[peak_pose], e.pose_s[next]);
    e.message = text;
  }
}

const char* errorKind(const std::exception& error) {
  if (dynamic_cast<const DegenerateError*>(&error)) return "DegenerateError";
  if (dynamic_cast<const NoModelError*>(&error)) return "NoModelError";
  if (dynamic_cast<const ConfigError*>(&error)) return "ConfigError";
  if (dynamic_cast<const Error*>(&error)) return "Error";
  return "std::exception";
}

}  // namespace

const char* toString(LayoutOutcome outcome) { return kOutcomeNames[static_cast<int>(outcome)]; }

AdequacyCounts& AdequacyCounts::operator+=(const AdequacyCounts& o) {
  segments += o.segments;
  adequate += o.adequate;
  adequate_within += o.adequate_within;
  adequate_tangent += o.adequate_tangent;
  exceeding += o.exceeding;
  exceeding_flagged += o.exceeding_flagged;
  tangent_flagged_only += o.tangent_flagged_only;
  return *this;
}

double AdequacyCounts::adequateWithinShare() const { return share(adequate_within, adequate); }
double AdequacyCounts::exceedingFlaggedShare() const { return share(exceeding_flagged, exceeding); }
double AdequacyCounts::adequateTangentShare() const { return share(adequate_tangent, adequate); }

AdequacyCounts scoreAdequacy(const std::vector<SegmentMeasure>& measured,
                             const std::vector<SegmentAdequacy>& estimates, double tolerance,
                             double max_tangent_deg) {
  AdequacyCounts c;
  for (const SegmentMeasure& m : measured) {
    const auto it = std::find_if(estimates.begin(), estimates.end(),
                                 [&](const SegmentAdequacy& a) { return a.segment == m.segment; });
    const bool flagged = it != estimates.end() && it->flagged;
    const bool tangent_flagged = it != estimates.end() && it->tangent_flagged;
    const bool adequate = !flagged && !tangent_flagged;
    const bool within = m.max_distance <= tolerance;
    ++c.segments;
    if (tangent_flagged && !flagged) ++c.tangent_flagged_only;
    if (adequate) {
      ++c.adequate;
      if (within) ++c.adequate_within;
      if (m.max_tangent_deg <= max_tangent_deg) ++c.adequate_tangent;
    }
    if (!within) {
      ++c.exceeding;
      if (flagged) ++c.exceeding_flagged;
    }
  }
  return c;
}

std::vector<SegmentAdequacy> reportedAdequacy(const planner::PlanReport& report) {
  std::vector<SegmentAdequacy> out;
  for (std::size_t i = 0; i < report.adequacy.segments.size(); ++i)
    out.push_back({i, report.adequacy.segments[i].estimate, report.adequacy.segments[i].flagged,
                   report.adequacy.segments[i].tangent_flagged});
  return out;
}

// The tolerance the judge measures against: the default from the layout's true noise (the planner
// flags against its own, from the noise it estimated).
double reportedTolerance(const planner::PlanReport&, const Layout& layout) {
  return defaultTolerance(layout.sigma);
}

planner::PlannerConfig studyConfig(const Layout& layout) {
  planner::PlannerConfig config;
  config.surface = layout.scan;
  return config;
}

LayoutEvaluation judgePlan(const Layout& layout, const planner::PlanResult& plan, const StudyConfig& config) {
  const CurveTruth& truth = layout.truth;
  LayoutEvaluation e;
  e.seed = layout.seed;
  e.family = layout.family;
  e.parameters = layout.parameters;
  e.planned = true;
  e.planned_closed = plan.report.closed;
  e.targets = plan.targets.size();
  e.poses = plan.poses.size();
  if (plan.targets.size() < 2 || plan.poses.empty()) {
    e.outcome = LayoutOutcome::kOtherError;
    e.message = "the plan has fewer than 2 targets or no poses";
    return e;
  }
  if (plan.report.closed != truth.closed()) {
    e.outcome = LayoutOutcome::kClosureWrong;
    e.message = std::string("planned ") + (plan.report.closed ? "closed" : "open") + ", the true curve is " +
                (truth.closed() ? "closed" : "open");
  }
  std::vector<double> target_s;  // the cleaned targets on the truth (noise << the distance between turns)
  for (const Eigen::Vector3d& t : plan.targets) target_s.push_back(truth.nearest(t).s);
  const std::size_t count = target_s.size(), segments = plan.report.closed ? count : count - 1;
  std::vector<Window> windows;
  for (std::size_t j = 0; j < segments; ++j) {
    windows.push_back(segmentWindow(truth, target_s[j], target_s[(j + 1) % count]));
    e.segments.push_back({j, target_s[j], target_s[(j + 1) % count], 0.0, 0.0});
  }
  mapPoses(truth, plan.poses, windows, plan.report.closed, config.densify, e);
  e.direction = travelDirection(truth, e.pose_s, plan.report.closed);
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    const std::size_t j = std::min(plan.poses[k].segment, segments - 1);
    const double error = angleDeg(plan.poses[k].k(), e.direction * truth.at(e.pose_s[k]).tangent);
    e.pose_tangent_deg.push_back(error);
    e.segments[j].max_tangent_deg = std::max(e.segments[j].max_tangent_deg, error);
  }
  checkAdvance(truth, plan.poses, plan.report.closed, config.backwards_tolerance, e);
  e.tolerance = reportedTolerance(plan.report, layout);
  e.sigma_estimate = plan.report.noise.sigma;
  e.sigma_true = layout.sigma;
  e.adequacy = scoreAdequacy(e.segments, reportedAdequacy(plan.report), e.tolerance, config.max_tangent_deg);
  return e;
}

JudgedPlan planAndJudge(const Layout& layout, const StudyConfig& config) {
  io::PointSet input;
  input.points = layout.points;
  input.source = "layout " + std::to_string(layout.seed);
  const planner::PlannerConfig plan_config = studyConfig(layout);
  const auto start = std::chrono::steady_clock::now();
  const auto failed = [&](LayoutOutcome outcome, const std::string& message) {
    JudgedPlan j;
    j.evaluation.seed = layout.seed;
    j.evaluation.family = layout.family;
    j.evaluation.parameters = layout.parameters;
    j.evaluation.outcome = outcome;
    j.evaluation.message = message;
    j.evaluation.plan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return j;
  };
  JudgedPlan j;
  try {
    j.plan = planner::plan(input, plan_config);
  } catch (const DataError& error) {
    const bool separate = std::string(error.what()).find("separate curves") != std::string::npos;
    return failed(separate ? LayoutOutcome::kSeparateCurves : LayoutOutcome::kOtherError,
                  std::string("DataError: ") + error.what());
  } catch (const std::exception& error) {
    return failed(LayoutOutcome::kOtherError, std::string(errorKind(error)) + ": " + error.what());
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  j.evaluation = judgePlan(layout, *j.plan, config);
  j.evaluation.plan_ms = ms;
  return j;
}

}  // namespace spacecurve::test
