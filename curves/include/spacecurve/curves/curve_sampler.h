#pragma once
/// \file curve_sampler.h
/// \brief Discrete points along a spline: the paper's equal parameter steps between targets.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "spacecurve/curves/cubic_spline3.h"

namespace spacecurve::curves {

/// \brief One discrete point of the curve.
struct CurveSample {
  std::size_t segment = 0;  ///< the target interval it lies in
  double u = 0.0;           ///< local position in [0, 1) within that interval
  double s = 0.0;           ///< arc length from the first sample
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// \brief `subdivisions` equal parameter steps in every segment (the paper: 10 equal parts).
/// \details Samples sit at `u = j / subdivisions`, `j = 0 .. subdivisions - 1`, so every target is a
/// sample (at `u = 0`). A closed curve does not repeat its first sample; an open curve ends with its last
/// target, as segment `segmentCount()` at `u = 0`.
/// \throws ConfigError when `subdivisions < 1`.
std::vector<CurveSample> sampleSubdivisions(const CubicSpline3& spline, int subdivisions);

}  // namespace spacecurve::curves
