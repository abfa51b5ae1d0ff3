#include "spacecurve/curves/sampling_adequacy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "spacecurve/common/error.h"
#include "spacecurve/common/parallel.h"

namespace spacecurve::curves {
namespace {

// Distance from `p` to the open spline's segment `segment`, by sampling and a few golden-section steps.
double distanceToSegment(const curves::CubicSpline3& spline, std::size_t segment, const Eigen::Vector3d& p) {
  constexpr int kSamples = 32;
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSamples; ++k) {
    const double d = (spline.position(segment, static_cast<double>(k) / kSamples) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  double lo = std::max(0.0, (best - 1.0) / kSamples), hi = std::min(1.0, (best + 1.0) / kSamples);
  const auto f = [&](double u) { return (spline.position(segment, u) - p).squaredNorm(); };
  for (int it = 0; it < 30; ++it) {
    const double a = lo + 0.381966 * (hi - lo), b = hi - 0.381966 * (hi - lo);
    if (f(a) < f(b))
      hi = b;
    else
      lo = a;
  }
  return std::sqrt(std::min(best_d, f(0.5 * (lo + hi))));
}

// The tangent estimate of each segment: atan(tangent_factor * noise + tangent_bias_factor * cut +
// tangent_sampling_factor * sampling slope).
void estimateTangents(const AdequacyConfig& config, const std::vector<double>* noise,
                      const std::vector<double>* bias, std::vector<SegmentAdequacy>& out) {
  const auto given = [](const std::vector<double>* v) { return v && !v->empty(); };
  if ((given(noise) && noise->size() != out.size()) || (given(bias) && bias->size() != out.size()))
    throw ConfigError("adequacy: " + std::to_string(out.size()) +
                      " tangent noises and biases expected, one per segment");
  if (!given(noise)) return;  // not estimated
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].tangent_noise = (*noise)[j];
    out[j].tangent_bias = given(bias) ? (*bias)[j] : 0.0;
    const double turn = config.tangent_factor * out[j].tangent_noise +
                        config.tangent_bias_factor * out[j].tangent_bias +
                        config.tangent_sampling_factor * out[j].tangent_sampling;
    out[j].tangent_deg = std::atan(turn) * 180.0 / M_PI;
    out[j].tangent_flagged = out[j].tangent_deg > config.max_tangent_deg;
  }
}

}  // namespace

void AdequacyConfig::validate() const {
  const std::pair<const char*, double> positive[] = {{"tolerance", tolerance},
                                                     {"exponent", exponent},
                                                     {"guard_factor", guard_factor},
                                                     {"max_tangent_deg", max_tangent_deg},
                                                     {"tangent_factor", tangent_factor}};
  for (const auto& [name, value] : positive)
    if (!(value > 0.0) || !std::isfinite(value))
      throw ConfigError(std::string("adequacy: ") + name + " must be finite and > 0, got " +
                        std::to_string(value));
  const std::pair<const char*, double> non_negative[] = {
      {"tangent_bias_factor", tangent_bias_factor}, {"tangent_sampling_factor", tangent_sampling_factor}};
  for (const auto& [name, value] : non_negative)
    if (!(value >= 0.0) || !std::isfinite(value))
      throw ConfigError(std::string("adequacy: ") + name + " must be finite and >= 0, got " +
                        std::to_string(value));
}

std::vector<double> leaveOneOutDistances(const Points3& targets, const SplineFittingConfig& spline,
                                         int window) {
  if (window < 1) throw ConfigError("adequacy window must be >= 1");
  const std::size_t n = targets.size();
  std::vector<double> out(n, 0.0);
  if (n < 3) return out;
  const auto w = static_cast<std::size_t>(window);
  parallelFor(n, threadsForItems(n), [&](std::size_t i) {
    if (!spline.closed && (i == 0 || i + 1 == n)) return;
    Points3 local;
    std::size_t gap = 0;  // the local segment that bridges the left-out target
    if (spline.closed) {
      const std::size_t side = std::min(w, (n - 1) / 2);
      for (std::size_t k = side; k >= 1; --k) local.push_back(targets[(i + n - k) % n]);
      gap = local.size() - 1;
      for (std::size_t k = 1; k <= side; ++k) local.push_back(targets[(i + k) % n]);
    } else {
      const std::size_t lo = i >= w ? i - w : 0, hi = std::min(n - 1, i + w);
      for (std::size_t k = lo; k <= hi; ++k)
        if (k != i) local.push_back(targets[k]);
      gap = i - 1 - lo;
    }
    SplineFittingConfig open = spline;
    open.closed = false;
    try {
      out[i] = distanceToSegment(interpolateSpline(local, open), gap, targets[i]);
    } catch (const DataError&) {  // coincident neighbours: no estimate
      out[i] = 0.0;
    }
  });
  return out;
}

std::vector<SegmentAdequacy> segmentAdequacy(const Points3& targets, const SplineFittingConfig& spline,
                                             const AdequacyConfig& config,
                                             const std::vector<double>* knot_noise,
                                             const std::vector<double>* knot_bias,
                                             const std::vector<double>* tangent_noise,
                                             const std::vector<double>* tangent_bias) {
  if ((knot_noise && knot_noise->size() != targets.size()) ||
      (knot_bias && knot_bias->size() != targets.size()))
    throw ConfigError("adequacy: one knot noise and bias per target expected");
  config.validate();
  const std::size_t n = targets.size();
  const std::size_t segments = spline.closed ? n : (n > 0 ? n - 1 : 0);
  std::vector<SegmentAdequacy> out(segments);
  if (n < 3) {
    estimateTangents(config, tangent_noise, tangent_bias, out);
    return out;
  }
  const std::vector<double> loo = leaveOneOutDistances(targets, spline, config.window);
  const auto gap = [&](std::size_t j) { return (targets[(j + 1) % n] - targets[j]).norm(); };  // segment j
  // A left-out target at x along a merged gap of length H sees the interpolation error's profile there,
  // about 16 (x (H - x) / H^2)^2 of its largest (a cubic's error between two knots, Hermite-like); scaled
  // back to the largest over H, then to this segment's own length.
  const auto scaled = [&](double loo_distance, double x, double merged, double h) {
    if (!(merged > 0.0)) return 0.0;
    const double r = x * (merged - x) / (merged * merged);
    const double profile = std::max(16.0 * r * r, config.min_profile);
    return loo_distance / profile * std::pow(h / merged, config.exponent);
  };
  std::vector<double> slope(segments, 0.0);  // the sampling error's size over each segment's length
  for (std::size_t j = 0; j < segments; ++j) {
    const double h = gap(j);
    double estimate = 0.0;
    // Target j leaves the gap (j-1, j+1); target j+1 leaves (j, j+2).
    const bool has_j = spline.closed || j >= 1, has_next = spline.closed || j + 2 < n;
    if (has_j) {
      const double before = gap((j + n - 1) % n);
      estimate = std::max(estimate, scaled(loo[j], before, before + h, h));
    }
    if (has_next) estimate = std::max(estimate, scaled(loo[(j + 1) % n], h, h + gap((j + 1) % n), h));
    slope[j] = h > 0.0 ? estimate / h : 0.0;
    if (knot_noise) {
      const double noise = config.noise_factor * std::max((*knot_noise)[j], (*knot_noise)[(j + 1) % n]);
      estimate = std::hypot(estimate, noise);
    }
    if (knot_bias) estimate += config.bias_factor * std::max((*knot_bias)[j], (*knot_bias)[(j + 1) % n]);
    out[j].estimate = config.guard_factor * estimate;
    out[j].flagged = out[j].estimate > config.tolerance;
  }
  // The tangent at a knot is shared by the segments on its two sides: a segment's tangent sees the sampling
  // error's slope of its neighbours as well as its own.
  for (std::size_t j = 0; j < segments; ++j) {
    double s = slope[j];
    if (spline.closed || j >= 1) s = std::max(s, slope[(j + segments - 1) % segments]);
    if (spline.closed || j + 1 < segments) s = std::max(s, slope[(j + 1) % segments]);
    out[j].tangent_sampling = s;
  }
  estimateTangents(config, tangent_noise, tangent_bias, out);
  return out;
}

}  // namespace spacecurve::curves
