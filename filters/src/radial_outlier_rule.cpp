#include "spacecurve/filters/radial_outlier_rule.h"

#include <algorithm>
#include <cmath>

#include "spacecurve/common/error.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::filters {
RadialOutlierResult findRadialOutliers(const Points3& points, const RadialOutlierConfig& config) {
  const double norm = config.axis.direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) throw ConfigError("radial outlier rule: axis direction is zero");
  if (!(config.max_sigmas > 0.0)) throw ConfigError("radial outlier rule: max sigmas must be > 0");
  RadialOutlierResult result;
  if (points.empty()) return result;
  const Eigen::Vector3d d = config.axis.direction / norm;
  result.radius.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d v = p - config.axis.point;
    result.radius.push_back((v - v.dot(d) * d).norm());
  }
  result.median_radius = median(result.radius);
  std::vector<double> deviation(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    deviation[i] = std::abs(result.radius[i] - result.median_radius);
  result.sigma = std::max(1.4826 * median(deviation), config.min_sigma_fraction * result.median_radius);
  result.threshold = config.max_sigmas * result.sigma;
  for (std::size_t i = 0; i < points.size(); ++i)
    (deviation[i] > result.threshold ? result.outliers : result.inliers).push_back(i);
  return result;
}

}  // namespace spacecurve::filters
