// The layout study of issue 14: its judge and adequacy scoring against constructed plans whose errors are
// known, and the quick study (a few hundred seeded layouts planned with the default configuration).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/layout_generator.h"
#include "support/layout_study.h"
#include "support/study_summary.h"

#ifndef SPACECURVE_QUICK_STUDY_LAYOUTS
#define SPACECURVE_QUICK_STUDY_LAYOUTS 150
#endif

namespace spacecurve::test {
namespace {

TEST(AdequacyScore, CountsAdequateExceedingAndFlaggedSegments) {
  // Tolerance 0.3: segments 0, 2 within, 1, 3, 4 over; 3 and 4 flagged, 2 flagged needlessly.
  const std::vector<SegmentMeasure> measured = {{0, 0, 1, 0.10, 1.0},
                                                {1, 1, 2, 0.50, 2.0},
                                                {2, 2, 3, 0.30, 4.0},
                                                {3, 3, 4, 0.90, 9.0},
                                                {4, 4, 5, 0.31, 0.5}};
  const std::vector<SegmentAdequacy> estimates = {
      {2, 0.4, true}, {3, 1.0, true}, {4, 0.35, true}, {0, 0.05, false}};
  const AdequacyCounts c = scoreAdequacy(measured, estimates, 0.3);
  EXPECT_EQ(c.segments, 5u);
  EXPECT_EQ(c.adequate, 2u);           // 0 (unflagged) and 1 (no estimate)
  EXPECT_EQ(c.adequate_within, 1u);    // 0
  EXPECT_EQ(c.adequate_tangent, 2u);   // 1.0 and 2.0 degrees
  EXPECT_EQ(c.exceeding, 3u);          // 1, 3, 4
  EXPECT_EQ(c.exceeding_flagged, 2u);  // 3, 4
  EXPECT_DOUBLE_EQ(c.adequateWithinShare(), 0.5);
  EXPECT_DOUBLE_EQ(c.exceedingFlaggedShare(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.adequateTangentShare(), 1.0);
  EXPECT_EQ(scoreAdequacy(measured, estimates, 0.3, 1.5).adequate_tangent, 1u);
  // A tangent flag makes a segment not adequate, but does not count as catching its distance.
  std::vector<SegmentAdequacy> with_tangent = estimates;
  with_tangent.push_back({1, 0.1, false, true});
  const AdequacyCounts t = scoreAdequacy(measured, with_tangent, 0.3);
  EXPECT_EQ(t.adequate, 1u);              // 0 only
  EXPECT_EQ(t.adequate_tangent, 1u);      // 1.0 degrees
  EXPECT_EQ(t.exceeding_flagged, 2u);     // still 3, 4: 1 exceeds, flagged for its tangent alone
  EXPECT_EQ(t.tangent_flagged_only, 1u);  // 1
  EXPECT_EQ(c.tangent_flagged_only, 0u);
  // Nothing flagged (today's report): every segment adequate, none of the exceeding ones caught.
  const AdequacyCounts none = scoreAdequacy(measured, {}, 0.3);
  EXPECT_EQ(none.adequate, 5u);
  EXPECT_EQ(none.adequate_within, 2u);
  EXPECT_EQ(none.exceeding_flagged, 0u);
  EXPECT_DOUBLE_EQ(none.exceedingFlaggedShare(), 0.0);
  AdequacyCounts sum = c;
  sum += none;
  EXPECT_EQ(sum.segments, 10u);
  EXPECT_EQ(sum.exceeding, 6u);
  EXPECT_DOUBLE_EQ(AdequacyCounts{}.adequateWithinShare(), 1.0);  // no segments: nothing wrong
  EXPECT_DOUBLE_EQ(defaultTolerance(0.01), 0.1);
  EXPECT_DOUBLE_EQ(defaultTolerance(0.2), 0.6000000000000001);
}

poses::Pose truthPose(const CurveTruth& truth, double s, std::size_t segment, double u) {
  const TruthSample t = truth.at(s);
  poses::Pose pose;
  const Eigen::Vector3d b = t.normal;
  pose.world_T_tool.linear() << t.tangent, b.cross(t.tangent), b;
  pose.world_T_tool.translation() = t.p;
  pose.segment = segment;
  pose.u = u;
  return pose;
}

// A perfect plan of `layout`: its targets sorted along the truth (from `start` on a closed curve), poses on
// the true curve at most 0.2 apart (at least 10 per interval), frames from the true tangent and normal.
planner::PlanResult perfectPlan(const Layout& layout, double start = 0.0) {
  const CurveTruth& truth = layout.truth;
  std::vector<double> s;
  for (const double v : layout.target_s)
    s.push_back(truth.closed() ? std::fmod(v - start + truth.length(), truth.length()) + start : v);
  std::sort(s.begin(), s.end());
  planner::PlanResult plan;
  plan.report.closed = truth.closed();
  for (const double v : s) plan.targets.push_back(truth.at(v).p);
  const std::size_t segments = truth.closed() ? s.size() : s.size() - 1;
  for (std::size_t j = 0; j < segments; ++j) {
    const double a = s[j], b = j + 1 < s.size() ? s[j + 1] : s[0] + truth.length();
    const int parts = std::max(10, static_cast<int>(std::ceil((b - a) / 0.2)));
    for (int k = 0; k < parts; ++k)
      plan.poses.push_back(truthPose(truth, a + (b - a) * k / parts, j, double(k) / parts));
  }
  if (!truth.closed()) plan.poses.push_back(truthPose(truth, s.back(), segments, 0.0));
  return plan;
}

double largestDistance(const LayoutEvaluation& e) {
  double d = 0;
  for (const SegmentMeasure& m : e.segments) d = std::max(d, m.max_distance);
  return d;
}

TEST(LayoutJudge, APerfectPlanSucceedsInEitherDirectionAndAcrossAClosedCurvesStart) {
  for (const std::uint64_t seed : {11u, 10u}) {  // a helix (open), a closed wave starting mid-curve
    const Layout layout = generateLayout(seed);
    planner::PlanResult plan = perfectPlan(layout, 0.37 * layout.truth.length());
    LayoutEvaluation e = judgePlan(layout, plan);
    EXPECT_EQ(e.outcome, LayoutOutcome::kSuccess) << e.message;
    EXPECT_EQ(e.direction, 1);
    EXPECT_EQ(e.segments.size(), layout.target_s.size() - (layout.truth.closed() ? 0 : 1));
    EXPECT_LT(largestDistance(e), 0.01);  // the straight moves between poses a tenth of a spacing apart
    for (const SegmentMeasure& m : e.segments) EXPECT_LT(m.max_tangent_deg, 0.01);
    EXPECT_EQ(e.adequacy.adequate_within, e.segments.size());
    // The same path travelled the other way round (frames turned with it): still right, direction -1.
    const int keep = layout.truth.closed() ? 1 : 0;  // a closed path still starts at its first target
    std::reverse(plan.poses.begin() + keep, plan.poses.end());
    std::reverse(plan.targets.begin() + keep, plan.targets.end());
    const std::size_t segments = e.segments.size();
    for (auto& pose : plan.poses) {
      pose.segment = segments - 1 - std::min(pose.segment, segments - 1);
      pose.world_T_tool.linear().col(0) *= -1.0;
      pose.world_T_tool.linear().col(1) *= -1.0;
    }
    e = judgePlan(layout, plan);
    EXPECT_EQ(e.outcome, LayoutOutcome::kSuccess) << e.message;
    EXPECT_EQ(e.direction, -1);
    for (const SegmentMeasure& m : e.segments) EXPECT_LT(m.max_tangent_deg, 0.01);
  }
}

// The longest target interval (not the first or last) of a plan: its poses are far enough apart to tell.
std::size_t longestSegment(const planner::PlanResult& plan) {
  std::size_t best = 1;
  for (std::size_t j = 1; j + 2 < plan.targets.size(); ++j)
    if ((plan.targets[j + 1] - plan.targets[j]).norm() > (plan.targets[best + 1] - plan.targets[best]).norm())
      best = j;
  return best;
}

std::size_t firstPoseOf(const planner::PlanResult& plan, std::size_t segment) {
  std::size_t k = 0;
  while (plan.poses[k].segment != segment) ++k;
  return k;
}

TEST(LayoutJudge, FindsAStepBackTheWrongClosureAndTheErrorsOfOneSegment) {
  const Layout layout = generateLayout(10);  // closed wave
  const planner::PlanResult perfect = perfectPlan(layout);
  const std::size_t j = longestSegment(perfect), first = firstPoseOf(perfect, j);
  planner::PlanResult plan = perfect;
  std::swap(plan.poses[first + 3], plan.poses[first + 4]);
  LayoutEvaluation e = judgePlan(layout, plan);
  EXPECT_EQ(e.outcome, LayoutOutcome::kBackwards);
  EXPECT_EQ(e.backwards_pose, first + 4) << e.message;

  // A slow retreat: segment j's poses replaced by 4,000 at true arc length a + (b - a) f(x), x = i / 4000,
  // f(x) = x + 0.3 sin(2 pi x), which rises to 0.593 at x = 0.339 and falls back to 0.407 at x = 0.661
  // (f' = 0 where cos(2 pi x) = -1 / (0.6 pi)): each step under 0.01, the retreat 0.186 (b - a).
  plan = perfect;
  const double a = e.segments[j].s0, b = e.segments[j].s1;
  ASSERT_LT((b - a) * (1 + 0.6 * M_PI) / 4000, 0.01);
  std::vector<poses::Pose> slow(plan.poses.begin(), plan.poses.begin() + static_cast<std::ptrdiff_t>(first));
  for (int i = 0; i < 4000; ++i) {
    const double x = i / 4000.0;
    slow.push_back(truthPose(layout.truth, a + (b - a) * (x + 0.3 * std::sin(2 * M_PI * x)), j, x));
  }
  for (const auto& pose : plan.poses)
    if (pose.segment > j) slow.push_back(pose);
  plan.poses = slow;
  e = judgePlan(layout, plan);
  EXPECT_EQ(e.outcome, LayoutOutcome::kBackwards);
  EXPECT_NEAR(e.max_retreat, 0.186 * (b - a), 0.002 * (b - a)) << e.message;

  plan = perfect;
  plan.report.closed = false;
  e = judgePlan(layout, plan);
  EXPECT_EQ(e.outcome, LayoutOutcome::kClosureWrong);

  // Segment j moved 1.0 off the curve along the surface normal, its tangents turned by 5 degrees about b.
  plan = perfect;
  for (auto& pose : plan.poses) {
    if (pose.segment != j) continue;
    pose.world_T_tool.translation() += 1.0 * pose.b();
    pose.world_T_tool.linear() =
        Eigen::AngleAxisd(5 * M_PI / 180, pose.b()).toRotationMatrix() * pose.world_T_tool.linear();
  }
  e = judgePlan(layout, plan);
  EXPECT_EQ(e.outcome, LayoutOutcome::kSuccess) << e.message;
  EXPECT_NEAR(e.segments[j].max_distance, 1.0, 1e-3);
  EXPECT_NEAR(e.segments[j].max_tangent_deg, 5.0, 0.01);
  EXPECT_LT(e.segments[j + 1].max_tangent_deg, 0.01);
  // The straight move from segment j - 1's last pose to the first displaced one: 4/5 of the way at 0.8.
  EXPECT_NEAR(e.segments[j - 1].max_distance, 0.8, 1e-2);
  EXPECT_LT(e.segments[j + 1].max_distance, 0.01);
  EXPECT_EQ(e.adequacy.exceeding, 2u);          // j - 1 and j (the tolerance is at most 0.6)
  EXPECT_EQ(e.adequacy.exceeding_flagged, 0u);  // nothing flagged: today's report has no estimate
}

// The quick study: SPACECURVE_QUICK_STUDY_LAYOUTS layouts from seed 1 (families in turn), planned with the
// default configuration and judged.
const StudySummary& quickStudy() {
  static const StudySummary summary = [] {
    StudySummary s;
    const auto start = std::chrono::steady_clock::now();
    for (std::uint64_t seed = 1; seed <= SPACECURVE_QUICK_STUDY_LAYOUTS; ++seed)
      s.add(evaluateLayout(generateLayout(seed)));
    std::printf("quick layout study: %d layouts (seeds 1-%d) in %.1f s\n", SPACECURVE_QUICK_STUDY_LAYOUTS,
                SPACECURVE_QUICK_STUDY_LAYOUTS,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    s.printTable(stdout);
    s.printRetreats(stdout);
    s.printExamples(stdout);
    return s;
  }();
  return summary;
}

// Prints the figures of today's code; asserts only that every layout was judged and none crashed the planner
// with anything but a spacecurve error.
TEST(LayoutStudy, QuickStudyFigures) {
  const StudySummary& s = quickStudy();
  const StudyTally& all = s.overall();
  EXPECT_EQ(all.layouts, static_cast<std::size_t>(SPACECURVE_QUICK_STUDY_LAYOUTS));
  std::size_t by_family = 0;
  for (int f = 0; f < kLayoutFamilies; ++f) by_family += s.family(static_cast<LayoutFamily>(f)).layouts;
  EXPECT_EQ(by_family, all.layouts);
  for (const auto& [seed, message] : all.examples[static_cast<int>(LayoutOutcome::kOtherError)])
    EXPECT_EQ(message.find("std::exception"), std::string::npos) << "seed " << seed << ": " << message;
  EXPECT_EQ(all.segment_distance.size(), all.adequacy.segments);
}

// The adequacy goals, met; success and tangent at the level measured on the 2,000-layout study
// (BENCHMARKS.md "Issue 14 layout study"), below the 99.5 % and 100 %: a regression floor, not the
// goal.
TEST(LayoutStudy, QuickStudyMeetsTheAdequacyGoalsAndHoldsTheMeasuredLevel) {
  const StudyTally& all = quickStudy().overall();
  const StudyGoals goals;
  // A share over few segments (the sanitizer tree's 20 layouts hold about 40 exceeding ones) is held to the
  // goal less two binomial standard errors; over 100 or more (150 layouts: about 300), to the goal itself.
  const auto floor = [](double goal, std::size_t n) {
    return n >= 100 || n == 0 ? goal : goal - 2.0 * std::sqrt(goal * (1.0 - goal) / static_cast<double>(n));
  };
  EXPECT_GE(all.adequacy.adequateWithinShare(), floor(goals.adequate_within, all.adequacy.adequate));
  EXPECT_GE(all.adequacy.exceedingFlaggedShare(), floor(goals.exceeding_flagged, all.adequacy.exceeding));
  // Success: the 2,000-layout study's 99.6 % (seeds 1-2000) holds seeds 1-150 at 100 %; the floor leaves
  // room for 2 of 150 (1 of the sanitizer tree's 20), not for a family's worth.
  EXPECT_GE(all.successShare(), all.layouts >= 100 ? 0.985 : 0.95);
  // Tangent: 99.89 % of the adequate segments on seeds 1-2000 (99.95 % of the successful layouts') since the
  // adequacy estimates the tangent too; 99.1 % before.
  EXPECT_GE(all.adequacy.adequateTangentShare(), all.layouts >= 100 ? 0.998 : 0.995);
}

}  // namespace
}  // namespace spacecurve::test

namespace spacecurve::test {
namespace {

// Layouts of the 2,000-layout study that failed before the fixes named; judged against their own truth.
// Under the sanitizers (clang rounding) only the ordering and spike cases, which do not hinge on a fit's
// score margin.
TEST(LayoutStudy, LayoutsThatFailedBeforeThisRoundArePlannedAlongTheirTruth) {
  struct Case {
    std::uint64_t seed;
    const char* was;
  };
  const Case cases[] = {
      {146, "helix, a 92 gap against a pitch of 89: the order jumped turns (orderAsHelix)"},
      {821, "helix: the order started mid-curve and jumped a turn (orderAsHelix)"},
      {212, "open seam, an outlier 6.7 off as its first target (an end spike)"},
#ifndef SPACECURVE_SANITIZED_BUILD
      {392, "open seam on one plane: no cylinder found (the arc's own cylinder)"},
      {1645, "2-period closed wave: R 199 for 91 (a round contender covering 290 degrees)"},
      {1987, "open seam: R 158 for 70, an outlier kept (the tighter contender)"},
#endif
  };
  for (const Case& c : cases) {
    const LayoutEvaluation e = evaluateLayout(generateLayout(c.seed));
    EXPECT_EQ(e.outcome, LayoutOutcome::kSuccess) << "seed " << c.seed << " (" << c.was << "): " << e.message;
  }
}

// Short open seams with an axial wave (30-58 degrees, seeds 4001-6000 of the study): their radius is past
// the targets' extent, and every candidate used to leave [0, extent] ("no cylinder found"). They are planned
// now along their truth, the report says the radius is past the extent (`plan` warns), and 4 of the 5 have
// the true radius; 5352's targets, 40 degrees of one curve, lie on a cylinder of about 206 as well as on its
// own of 79, which is what the warning is for.
TEST(LayoutStudy, ShortSeamsPastTheirExtentArePlannedAndSaySo) {
  std::size_t right_radius = 0;
  for (const std::uint64_t seed : {4017u, 4772u, 4962u, 5352u, 5712u}) {
    const Layout layout = generateLayout(seed);
    ASSERT_EQ(layout.family, LayoutFamily::kOpenSeam);
    const JudgedPlan j = planAndJudge(layout);
    EXPECT_EQ(j.evaluation.outcome, LayoutOutcome::kSuccess)
        << "seed " << seed << ": " << j.evaluation.message;
    if (j.evaluation.outcome != LayoutOutcome::kSuccess || !j.plan) continue;
    ASSERT_TRUE(j.plan->report.cylinder) << "seed " << seed;
    EXPECT_TRUE(j.plan->report.cylinder_wide_radius) << "seed " << seed;
    const double radius = j.plan->report.cylinder->radius;
    right_radius += std::abs(radius - layout.surface.radius) < 0.04 * layout.surface.radius ? 1 : 0;
  }
  EXPECT_GE(right_radius, 4u);
}

}  // namespace
}  // namespace spacecurve::test
