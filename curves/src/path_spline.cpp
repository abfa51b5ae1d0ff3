#include "spacecurve/curves/path_spline.h"

#include <cmath>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/tangent_noise.h"

namespace spacecurve::curves {

void PathSplineConfig::validate() const {
  if (smoothing != kAutoSmoothing && !(std::isfinite(smoothing) && smoothing >= 0.0))
    throw ConfigError("smoothing", "must be auto, 0 (interpolate) or a finite distance > 0");
  if (!(noise_dimensions > 0.0)) throw ConfigError("noise_dimensions", "must be > 0");
  if (!(max_noise_sigmas > 0.0)) throw ConfigError("max_noise_sigmas", "must be > 0");
}

PathSplineResult fitPathSpline(const Points3& targets, bool closed, double sigma,
                               const PathSplineConfig& config, const std::vector<double>* parameter) {
  config.validate();
  PathSplineResult out;
  SplineFittingConfig interpolation{config.parameterization, closed, config.end_condition};
  if (config.smoothing > 0.0) {  // within E of every target: the spline's own knots
    out.spline = smoothingSpline(targets, config.smoothing, parameter, closed);
    out.knot_noise.assign(targets.size(), 0.0);  // unknown: the smoothing is not chosen for the noise
    out.knot_bias.assign(targets.size(), 0.0);
    out.knots.reserve(targets.size());
    for (std::size_t i = 0; i < targets.size(); ++i)
      out.knots.push_back(i < out.spline.segmentCount() ? out.spline.position(i, 0.0)
                                                        : out.spline.position(i - 1, 1.0));
  } else {
    SmoothedTargets smoothed;
    if (config.smoothing == kAutoSmoothing)
      smoothed = smoothForNoise(targets, sigma, closed, config.noise_dimensions, config.max_noise_sigmas);
    else
      smoothed.points = targets;
    out.lambda = smoothed.lambda;
    out.knot_noise.assign(targets.size(), sigma);
    for (std::size_t i = 0; i < smoothed.noise_gain.size() && i < targets.size(); ++i)
      out.knot_noise[i] = sigma * smoothed.noise_gain[i];
    out.knot_bias.assign(targets.size(), 0.0);
    for (std::size_t i = 0; i < smoothed.bias.size() && i < targets.size(); ++i)
      out.knot_bias[i] = smoothed.bias[i];
    out.spline = interpolateSpline(smoothed.points, interpolation);
    out.tangent_noise = tangentNoise(out.spline, interpolation, smoothed.smoother.get(), sigma);
    if (smoothed.smoother)  // the weight was chosen from these targets
      for (double& t : out.tangent_noise) t *= kWeightChoiceNoise;
    if (!out.tangent_noise.empty())
      out.tangent_bias = tangentBias(out.spline, interpolation, smoothed.bias_offsets);
    out.knots = std::move(smoothed.points);
  }
  double total = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double d = (out.knots[i] - targets[i]).norm();
    out.max_target_deviation = std::max(out.max_target_deviation, d);
    total += d * d;
  }
  if (!targets.empty()) out.rms_target_deviation = std::sqrt(total / static_cast<double>(targets.size()));
  return out;
}

}  // namespace spacecurve::curves
