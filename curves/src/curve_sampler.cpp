#include "spacecurve/curves/curve_sampler.h"

#include "spacecurve/common/error.h"

namespace spacecurve::curves {

std::vector<CurveSample> sampleSubdivisions(const CubicSpline3& spline, int subdivisions) {
  if (subdivisions < 1) throw ConfigError("subdivisions must be >= 1, got " + std::to_string(subdivisions));
  std::vector<CurveSample> samples;
  const std::size_t segments = spline.segmentCount();
  samples.reserve(segments * static_cast<std::size_t>(subdivisions) + 1);
  double before = 0.0;  // arc length up to the start of the current segment
  for (std::size_t i = 0; i < segments; ++i) {
    for (int j = 0; j < subdivisions; ++j) {
      const double u = static_cast<double>(j) / subdivisions;
      samples.push_back({i, u, before + (j == 0 ? 0.0 : spline.arcLength(i, u)), spline.position(i, u)});
    }
    before += spline.arcLength(i);
  }
  if (!spline.closed() && segments > 0) samples.push_back({segments, 0.0, before, spline.position(segments - 1, 1.0)});
  return samples;
}

}  // namespace spacecurve::curves
