#pragma once
// The judge of the layout study (issue 14): plans a generated layout with the default configuration and
// measures the result against the layout's truth: one curve, closure, every pose advancing along the true
// curve, and per target interval the path's largest distance from the true curve and its largest tangent
// error; then scores the planner's per-segment adequacy estimates against those measurements.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "spacecurve/planner/planner.h"
#include "support/layout_generator.h"

namespace spacecurve::test {

enum class LayoutOutcome { kSuccess, kSeparateCurves, kClosureWrong, kBackwards, kOtherError };
inline constexpr int kLayoutOutcomes = 5;
const char* toString(
    LayoutOutcome outcome);  ///< success, separate curves, closure wrong, backwards, other error

/// What the study measured on one target interval of the plan (pose field `segment`).
struct SegmentMeasure {
  std::size_t segment = 0;
  double s0 = 0.0, s1 = 0.0;     ///< true arc length of its two bracketing targets
  double max_distance = 0.0;     ///< of the path (poses and straight moves between them) from the true curve
  double max_tangent_deg = 0.0;  ///< between a pose's k and the true tangent (travel direction) at it
};

/// The planner's adequacy estimate of one segment, as planned for PlanReport::adequacy.
struct SegmentAdequacy {
  std::size_t segment = 0;
  double estimate = 0.0;         ///< estimated largest distance of the path from the real curve
  bool flagged = false;          ///< estimate above the tolerance: "add a target between ..."
  bool tangent_flagged = false;  ///< tangent estimate above its limit (not adequate either)
};

/// Counts of segments by estimate and measurement; shares are 1 when their denominator is 0.
struct AdequacyCounts {
  std::size_t segments = 0;
  std::size_t adequate = 0;              ///< flagged neither for the distance nor for the tangent
  std::size_t adequate_within = 0;       ///< adequate, measured distance within the tolerance
  std::size_t adequate_tangent = 0;      ///< adequate, tangent error at most the limit
  std::size_t exceeding = 0;             ///< measured distance above the tolerance
  std::size_t exceeding_flagged = 0;     ///< ... and flagged for the distance (a tangent flag does not count)
  std::size_t tangent_flagged_only = 0;  ///< flagged for the tangent and not for the distance
  AdequacyCounts& operator+=(const AdequacyCounts& other);
  double adequateWithinShare() const;    ///< goal >= 0.99
  double exceedingFlaggedShare() const;  ///< goal >= 0.95
  double adequateTangentShare() const;   ///< goal 1 (tangent error <= 3 degrees on adequate segments)
};

/// Scores `estimates` against `measured` at `tolerance`; a segment missing from `estimates` is adequate.
AdequacyCounts scoreAdequacy(const std::vector<SegmentMeasure>& measured,
                             const std::vector<SegmentAdequacy>& estimates, double tolerance,
                             double max_tangent_deg = 3.0);

/// The default tolerance: the larger of 3 sigma and 0.1.
inline double defaultTolerance(double sigma) { return sigma * 3.0 > 0.1 ? sigma * 3.0 : 0.1; }

/// The report's per-segment estimates and tolerance. Today's report has none: nothing is flagged and the
/// tolerance is defaultTolerance of the true sigma. Wire them to report.adequacy / report.tolerance here.
std::vector<SegmentAdequacy> reportedAdequacy(const planner::PlanReport& report);
double reportedTolerance(const planner::PlanReport& report, const Layout& layout);

/// How the judge measures.
struct StudyConfig {
  double backwards_tolerance =
      0.01;         ///< a pose farther than this behind an earlier one (true arc length): backwards
  int densify = 4;  ///< points on each straight move between consecutive poses
  double max_tangent_deg = 3.0;
};

/// The verdict on one layout, with what was measured.
struct LayoutEvaluation {
  std::uint64_t seed = 0;
  LayoutFamily family = LayoutFamily::kClosedWave;
  LayoutOutcome outcome = LayoutOutcome::kSuccess;
  std::string parameters;  ///< the layout's (Layout::parameters)
  std::string message;     ///< the error, or where the path went wrong
  std::size_t backwards_pose = std::numeric_limits<std::size_t>::max();  ///< first pose that stepped back
  /// The largest retreat along the true curve: how far a pose is behind the farthest pose before it.
  double max_retreat = 0.0;
  double plan_ms = 0.0;
  bool planned = false, planned_closed = false;
  std::size_t targets = 0, poses = 0;
  int direction = 1;  ///< +1: travel along increasing true arc length
  double tolerance = 0.0;
  double sigma_estimate = 0.0, sigma_true = 0.0;  ///< the planner's noise estimate and the layout's noise
  std::vector<SegmentMeasure> segments;
  std::vector<double> pose_s, pose_distance, pose_tangent_deg;  ///< per pose: true arc length, errors
  AdequacyCounts adequacy;
};

/// The default configuration (robust method) with only `surface` set for the sphere and saddle families.
planner::PlannerConfig studyConfig(const Layout& layout);
/// The verdict and the plan it judged (none when the planner threw).
struct JudgedPlan {
  LayoutEvaluation evaluation;
  std::optional<planner::PlanResult> plan;
};
/// Plans `layout` with studyConfig and judges the result.
JudgedPlan planAndJudge(const Layout& layout, const StudyConfig& config = {});
inline LayoutEvaluation evaluateLayout(const Layout& layout, const StudyConfig& config = {}) {
  return planAndJudge(layout, config).evaluation;
}
/// Judges a plan of `layout` (closure, advance, per-segment errors, adequacy); sets everything but plan_ms.
LayoutEvaluation judgePlan(const Layout& layout, const planner::PlanResult& plan,
                           const StudyConfig& config = {});

}  // namespace spacecurve::test
