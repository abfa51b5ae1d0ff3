// The order stage of plan(): the targets in travel order (by angle about the axis, or along the curve), the
// targets' noise, and the spikes the ordering threaded onto the curve.
#include <algorithm>
#include <sstream>
#include <string>

#include "pick.h"
#include "spacecurve/common/error.h"
#include "spacecurve/curves/spike_filter.h"
#include "spacecurve/fitting/noise_estimate.h"
#include "spacecurve/planner/plan_stages.h"

namespace spacecurve::planner {
namespace {

// The dense path keeps the largest curve when every other one is a small cluster of strays.
void checkStrayCurves(const std::vector<std::size_t>& sizes, double fraction) {
  if (sizes.size() < 2 || static_cast<double>(sizes[1]) < fraction * static_cast<double>(sizes[0])) return;
  std::string list;
  const std::size_t shown = std::min<std::size_t>(10, sizes.size());
  for (std::size_t k = 0; k < shown; ++k) list += (k == 0 ? "" : ", ") + std::to_string(sizes[k]);
  if (shown < sizes.size()) list += " and " + std::to_string(sizes.size() - shown) + " more";
  std::ostringstream percent;
  percent << fraction * 100.0;
  throw DataError("the thinned targets form " + std::to_string(sizes.size()) + " separate curves (sizes " +
                  list + "), the second too big for strays (under " + percent.str() +
                  " % of the largest); expected one curve, or `largest_curve` to keep the biggest");
}

// The paper: by angle about the axis (z).
OrderStageResult byAngle(const Points3& candidates, const OrderStageConfig& config, PlanReport& report) {
  curves::AngleOrderingConfig ordering;
  ordering.axis = config.axis;
  ordering.closure = config.closure;
  ordering.max_closing_gap = config.max_closing_gap;
  const curves::CurveOrder order = curves::orderByAngle(candidates, ordering);
  report.closed = order.closed;
  report.largest_gap = order.largest_gap;
  report.median_step = order.median_step;
  return {pick(candidates, order.order), {}, order.closed};
}

// kRobust: along the curve (helices, seams), counter-clockwise about the recovered axis.
OrderStageResult alongCurve(const Points3& candidates, const OrderStageConfig& config, PlanReport& report) {
  curves::CurveOrderingConfig ordering;
  ordering.closure = config.closure;
  ordering.keep_largest = config.largest_curve || config.dense;  // dense: stray curves are checked below
  ordering.max_gap = config.max_gap;
  ordering.min_curve_points = config.min_targets;
  if (config.has_axis) ordering.axis = config.axis;
  ordering.unroll_helix = !config.dense;  // dense samples of a band are no helix's targets
  const curves::CurveOrderingResult order = curves::orderAlongCurve(candidates, ordering);
  if (config.dense && !config.largest_curve) checkStrayCurves(order.curve_sizes, config.stray_curve_fraction);
  report.closed = order.order.closed;
  report.largest_gap = order.order.largest_gap;
  report.median_step = order.order.median_step;
  report.curve_sizes = order.curve_sizes;
  report.curve_dropped = order.dropped;
  report.stray_targets = order.strays;
  report.max_gap = config.max_gap;
  report.breaks = order.breaks;
  report.largest_gaps = order.largest_gaps;
  report.closure = order.closure;
  OrderStageResult out{pick(candidates, order.order.order), order.parameter, order.order.closed};
  if (out.targets.size() < config.min_targets)
    throw DataError("the largest curve has " + std::to_string(out.targets.size()) +
                    " targets; expected at least " + std::to_string(config.min_targets));
  return out;
}

}  // namespace

OrderStageResult orderTargets(const Points3& candidates, const OrderStageConfig& config, PlanReport& report) {
  report.order = config.method;
  return config.method == OrderMethod::kAngle ? byAngle(candidates, config, report)
                                              : alongCurve(candidates, config, report);
}

void estimateNoise(const OrderStageResult& order, bool dense, const std::vector<double>& residuals,
                   PlanReport& report) {
  if (!dense && !residuals.empty()) {
    report.noise.sigma = fitting::noiseFromSurfaceDistances(residuals);
    report.noise.source = report.cylinder ? "cylinder" : "surface";
  } else {
    report.noise.sigma = fitting::noiseAlongCurve(order.targets, order.closed);
    report.noise.source = "along the curve";
  }
}

void removeSpikes(OrderStageResult& order, PlanReport& report) {
  curves::SpikeConfig spikes;
  spikes.min_height = kNoiseMergeSigmas * report.noise.sigma;
  const std::vector<std::size_t> found = curves::findSpikes(order.targets, order.closed, spikes);
  if (found.empty() || order.targets.size() - found.size() < 4) return;
  std::vector<char> drop(order.targets.size(), 0);
  for (const std::size_t i : found) {
    drop[i] = 1;
    report.spikes.push_back(order.targets[i]);
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < order.targets.size(); ++i) {
    if (drop[i]) continue;
    order.targets[kept] = order.targets[i];
    if (!order.parameter.empty()) order.parameter[kept] = order.parameter[i];
    ++kept;
  }
  order.targets.resize(kept);
  if (!order.parameter.empty()) order.parameter.resize(kept);
}

}  // namespace spacecurve::planner
