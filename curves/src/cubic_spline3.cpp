#include "spacecurve/curves/cubic_spline3.h"

#include <algorithm>
#include <array>
#include <cassert>

#include <Eigen/Geometry>

namespace spacecurve::curves {

CubicSpline3::CubicSpline3(std::vector<double> knots, std::vector<Segment> segments, bool closed)
    : knots_(std::move(knots)), segments_(std::move(segments)), closed_(closed) {
  assert(knots_.size() == segments_.size() + 1);
}

std::size_t CubicSpline3::segmentAt(double t) const {
  if (segments_.empty()) return 0;
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - knots_.begin()) - 1));
  return std::min(i, segments_.size() - 1);
}

Eigen::Vector3d CubicSpline3::position(std::size_t i, double u) const {
  const Segment& s = segments_[i];
  const double h = u * segmentSpan(i);
  return s.a + h * (s.b + h * (s.c + h * s.d));
}

Eigen::Vector3d CubicSpline3::derivative(std::size_t i, double u) const {
  const Segment& s = segments_[i];
  const double h = u * segmentSpan(i);
  return s.b + h * (2.0 * s.c + 3.0 * h * s.d);
}

Eigen::Vector3d CubicSpline3::secondDerivative(std::size_t i, double u) const {
  const Segment& s = segments_[i];
  const double h = u * segmentSpan(i);
  return 2.0 * s.c + 6.0 * h * s.d;
}

namespace {
double localU(const CubicSpline3& c, std::size_t i, double t) { return (t - c.knots()[i]) / c.segmentSpan(i); }
}  // namespace

Eigen::Vector3d CubicSpline3::positionAt(double t) const {
  const std::size_t i = segmentAt(t);
  return position(i, localU(*this, i, t));
}
Eigen::Vector3d CubicSpline3::derivativeAt(double t) const {
  const std::size_t i = segmentAt(t);
  return derivative(i, localU(*this, i, t));
}
Eigen::Vector3d CubicSpline3::secondDerivativeAt(double t) const {
  const std::size_t i = segmentAt(t);
  return secondDerivative(i, localU(*this, i, t));
}

double CubicSpline3::curvature(std::size_t i, double u) const {
  const Eigen::Vector3d d1 = derivative(i, u), d2 = secondDerivative(i, u);
  const double speed = d1.norm();
  if (speed == 0.0) return 0.0;
  return d1.cross(d2).norm() / (speed * speed * speed);
}

double CubicSpline3::arcLength(std::size_t i, double u) const {
  // 8-point Gauss-Legendre nodes and weights on [-1, 1].
  static constexpr std::array<double, 4> kNode{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                               0.9602898564975363};
  static constexpr std::array<double, 4> kWeight{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                                 0.1012285362903763};
  const double half = 0.5 * u;
  double sum = 0.0;
  for (std::size_t k = 0; k < kNode.size(); ++k)
    sum += kWeight[k] * (derivative(i, half * (1.0 - kNode[k])).norm() + derivative(i, half * (1.0 + kNode[k])).norm());
  return sum * half * segmentSpan(i);
}

double CubicSpline3::length() const {
  double total = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) total += arcLength(i);
  return total;
}

}  // namespace spacecurve::curves
