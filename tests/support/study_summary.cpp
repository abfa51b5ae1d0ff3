#include "support/study_summary.h"

#include <algorithm>
#include <cmath>

namespace spacecurve::test {

namespace {

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
  return text;
}

// "99.9 % (part/whole)", with `digits` decimals (2 where the share is close to 100 %: 99.95 is no 100.0).
std::string shareOf(std::size_t part, std::size_t whole, int digits = 1) {
  if (whole == 0) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f %% (%zu/%zu)", digits,
                100.0 * static_cast<double>(part) / static_cast<double>(whole), part, whole);
  return text;
}

void printRow(std::FILE* out, const char* name, const StudyTally& t) {
  const auto count = [&](LayoutOutcome o) { return t.outcomes[static_cast<int>(o)]; };
  const AdequacyCounts& a = t.adequacy;
  std::fprintf(
      out,
      "| %s | %zu | %s | %zu | %zu | %zu | %zu | %s | %s | %s | %.3f / %.2f | %.2f / %.1f | %.1f / %.1f | "
      "%.2f, %.2f, %.2f |\n",
      name, t.layouts, percent(t.successShare()).c_str(), count(LayoutOutcome::kSeparateCurves),
      count(LayoutOutcome::kClosureWrong), count(LayoutOutcome::kBackwards),
      count(LayoutOutcome::kOtherError), shareOf(a.adequate_within, a.adequate).c_str(),
      shareOf(a.exceeding_flagged, a.exceeding).c_str(), shareOf(a.adequate_tangent, a.adequate).c_str(),
      quantile(t.segment_distance, 0.95), quantile(t.segment_distance, 1.0),
      quantile(t.segment_tangent_deg, 0.95), quantile(t.segment_tangent_deg, 1.0), quantile(t.plan_ms, 0.5),
      quantile(t.plan_ms, 1.0), quantile(t.sigma_ratio, 0.05), quantile(t.sigma_ratio, 0.5),
      quantile(t.sigma_ratio, 0.95));
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(std::floor(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

void StudyTally::add(const LayoutEvaluation& e, std::size_t max_examples) {
  ++layouts;
  const int kind = static_cast<int>(e.outcome);
  ++outcomes[kind];
  if (e.outcome != LayoutOutcome::kSuccess && examples[kind].size() < max_examples)
    examples[kind].push_back(
        {e.seed, std::string(toString(e.family)) + ": " + e.message + "\n    (" + e.parameters + ")"});
  plan_ms.push_back(e.plan_ms);
  if (e.planned) max_retreat.push_back(e.max_retreat);
  if (e.planned && e.sigma_true > 0.0) sigma_ratio.push_back(e.sigma_estimate / e.sigma_true);
  adequacy += e.adequacy;
  if (e.outcome == LayoutOutcome::kSuccess) adequacy_success += e.adequacy;
  for (const SegmentMeasure& m : e.segments) {
    segment_distance.push_back(m.max_distance);
    segment_tangent_deg.push_back(m.max_tangent_deg);
  }
}

double StudyTally::successShare() const {
  return layouts == 0 ? 0.0 : static_cast<double>(outcomes[0]) / static_cast<double>(layouts);
}

void StudySummary::add(const LayoutEvaluation& e) {
  families_[static_cast<int>(e.family)].add(e);
  overall_.add(e);
}

void StudySummary::printTable(std::FILE* out) const {
  std::fprintf(out,
               "| family | layouts | success | separate curves | closure wrong | backwards | other error | "
               "adequate segments within tolerance | exceeding segments flagged | adequate segments tangent "
               "<= 3 deg | "
               "segment distance p95 / max | segment tangent deg p95 / max | plan ms median / max | "
               "sigma estimate / true p5, median, p95 |\n");
  std::fprintf(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int f = 0; f < kLayoutFamilies; ++f)
    if (families_[f].layouts > 0) printRow(out, toString(static_cast<LayoutFamily>(f)), families_[f]);
  printRow(out, "**all**", overall_);
  const AdequacyCounts& a = overall_.adequacy;
  const AdequacyCounts& s = overall_.adequacy_success;
  std::fprintf(out,
               "\nsegments flagged for the tangent alone: %s; adequate segments tangent <= 3 deg on the "
               "layouts planned right (%zu): %s\n",
               shareOf(a.tangent_flagged_only, a.segments).c_str(), overall_.outcomes[0],
               shareOf(s.adequate_tangent, s.adequate, 2).c_str());
}

void StudySummary::printExamples(std::FILE* out) const {
  for (int kind = 1; kind < kLayoutOutcomes; ++kind) {
    const auto& list = overall_.examples[kind];
    if (list.empty()) continue;
    std::fprintf(out, "%s (%zu), e.g.:\n", toString(static_cast<LayoutOutcome>(kind)),
                 overall_.outcomes[kind]);
    for (const auto& [seed, message] : list)
      std::fprintf(out, "  --seed %llu: %s\n", static_cast<unsigned long long>(seed), message.c_str());
  }
}

void StudySummary::printRetreats(std::FILE* out) const {
  std::fprintf(
      out, "planned layouts (%zu) whose poses go back along the true curve (largest retreat) by more than",
      overall_.max_retreat.size());
  for (const double limit : {0.01, 0.1, 1.0, 10.0}) {
    const auto n = std::count_if(overall_.max_retreat.begin(), overall_.max_retreat.end(),
                                 [&](double d) { return d > limit; });
    std::fprintf(out, " %g: %ld,", limit, static_cast<long>(n));
  }
  std::fprintf(out, " (any outcome)\n");
}

}  // namespace spacecurve::test
