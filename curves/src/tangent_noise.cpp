#include "spacecurve/curves/tangent_noise.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "spacecurve/common/error.h"
#include "spacecurve/common/parallel.h"

namespace spacecurve::curves {
namespace {

constexpr int kPointsPerSegment = 5;  // u = 0, 1/4, ..., 1

// The sums of d_i(t)^2 at the segments' points, over the columns i of one block.
struct DerivativeVariance {
  std::vector<double> sum;
  DerivativeVariance& operator+=(const DerivativeVariance& o) {
    if (sum.empty()) sum.assign(o.sum.size(), 0.0);
    for (std::size_t k = 0; k < o.sum.size(); ++k) sum[k] += o.sum[k];
    return *this;
  }
};

}  // namespace

std::vector<double> tangentNoise(const CubicSpline3& path, const SplineFittingConfig& interpolation,
                                 const Smoother* smoother, double sigma, std::size_t max_targets) {
  const std::size_t segments = path.segmentCount();
  const bool closed = path.closed();
  const std::size_t n = closed ? segments : segments + 1;
  if (!(sigma > 0.0) || segments == 0 || n < (closed ? 3u : 2u) || n > max_targets) return {};
  if (smoother && smoother->targets() != n)
    throw ConfigError("tangentNoise: a smoother of " + std::to_string(n) + " targets expected, got " +
                      std::to_string(smoother->targets()));
  SplineFittingConfig config = interpolation;
  config.closed = closed;
  const std::size_t points = segments * kPointsPerSegment;
  const auto column = [&](std::size_t i) {
    if (smoother) return smoother->column(i);
    Points3 impulse(n, Eigen::Vector3d::Zero());  // interpolated as given: H = I
    impulse[i].x() = 1.0;
    return impulse;
  };
  const auto block = [&](std::size_t begin, std::size_t end, DerivativeVariance& v) {
    v.sum.assign(points, 0.0);
    for (std::size_t i = begin; i < end; ++i) {
      const CubicSpline3 response = interpolateSplineAt(column(i), path.knots(), config);
      for (std::size_t j = 0; j < segments; ++j)
        for (int k = 0; k < kPointsPerSegment; ++k) {
          const double d = response.derivative(j, k / (kPointsPerSegment - 1.0)).x();
          v.sum[j * kPointsPerSegment + k] += d * d;
        }
    }
  };
  const DerivativeVariance total =
      blockedReduce<DerivativeVariance>(n, threadsForItems(n * n * 8), block, 64);
  std::vector<double> out(segments, 0.0);
  for (std::size_t j = 0; j < segments; ++j)
    for (int k = 0; k < kPointsPerSegment; ++k) {
      const double speed = path.derivative(j, k / (kPointsPerSegment - 1.0)).norm();
      if (speed > 0.0)
        out[j] = std::max(out[j], sigma * std::sqrt(total.sum[j * kPointsPerSegment + k]) / speed);
    }
  return out;
}

std::vector<double> tangentBias(const CubicSpline3& path, const SplineFittingConfig& interpolation,
                                const Points3& offsets) {
  const std::size_t segments = path.segmentCount();
  const bool closed = path.closed();
  const std::size_t n = closed ? segments : segments + 1;
  if (offsets.empty() || segments == 0) return {};
  if (offsets.size() != n)
    throw ConfigError("tangentBias: " + std::to_string(n) + " offsets expected, got " +
                      std::to_string(offsets.size()));
  SplineFittingConfig config = interpolation;
  config.closed = closed;
  const CubicSpline3 response = interpolateSplineAt(offsets, path.knots(), config);
  std::vector<double> out(segments, 0.0);
  for (std::size_t j = 0; j < segments; ++j)
    for (int k = 0; k < kPointsPerSegment; ++k) {
      const double u = k / (kPointsPerSegment - 1.0);
      const Eigen::Vector3d velocity = path.derivative(j, u);
      const double speed = velocity.norm();
      if (!(speed > 0.0)) continue;
      const Eigen::Vector3d d = response.derivative(j, u), t = velocity / speed;
      out[j] = std::max(out[j], (d - d.dot(t) * t).norm() / speed);
    }
  return out;
}

}  // namespace spacecurve::curves
