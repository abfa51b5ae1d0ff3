#pragma once
// Tallies of the layout study per family and overall, and their Markdown table.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "support/layout_study.h"

namespace spacecurve::test {

/// What the study counted over a set of layouts.
struct StudyTally {
  std::size_t layouts = 0;
  std::array<std::size_t, kLayoutOutcomes> outcomes{};
  AdequacyCounts adequacy;          ///< over the segments of every layout that was planned
  AdequacyCounts adequacy_success;  ///< over the segments of the layouts planned right only
  std::vector<double> plan_ms;
  std::vector<double> max_retreat;                            ///< of each planned layout
  std::vector<double> segment_distance, segment_tangent_deg;  ///< each segment's largest errors
  std::vector<double>
      sigma_ratio;  ///< of each planned layout: the planner's noise estimate over the true sigma
  /// The first few layouts of each failure kind: seed, then family, message and the layout's parameters.
  std::array<std::vector<std::pair<std::uint64_t, std::string>>, kLayoutOutcomes> examples;

  void add(const LayoutEvaluation& e, std::size_t max_examples = 8);
  double successShare() const;
};

/// The goals: 99.5 % of layouts right; 99 % of adequate segments within the tolerance; 95 % of the
/// segments over it flagged; every adequate segment's tangent error at most 3 degrees.
struct StudyGoals {
  double success = 0.995, adequate_within = 0.99, exceeding_flagged = 0.95, adequate_tangent = 1.0;
};

class StudySummary {
 public:
  void add(const LayoutEvaluation& e);
  const StudyTally& family(LayoutFamily f) const { return families_[static_cast<int>(f)]; }
  const StudyTally& overall() const { return overall_; }
  /// The table: one row per family that has layouts, then all.
  void printTable(std::FILE* out) const;
  /// A few seeds of each failure kind with their messages.
  void printExamples(std::FILE* out) const;
  /// How many planned layouts go back by more than 0.01, 0.1, 1 and 10 (the judge's threshold is 0.01).
  void printRetreats(std::FILE* out) const;

 private:
  std::array<StudyTally, kLayoutFamilies> families_;
  StudyTally overall_;
};

/// The value at fraction q (0..1) of the sorted values (nearest rank); 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace spacecurve::test
