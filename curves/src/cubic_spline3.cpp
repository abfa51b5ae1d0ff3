#include "spacecurve/curves/cubic_spline3.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

#include "spacecurve/common/parallel.h"

namespace spacecurve::curves {

namespace {

// The roots in (0, 1) of the cubic c0 + c1 x + c2 x^2 + c3 x^3, ascending: the cubic is monotone between
// the roots of its derivative, and each monotone stretch with a sign change holds one root (bisection, to
// the last bit).
int cubicRootsInUnit(double c0, double c1, double c2, double c3, std::array<double, 3>& roots) {
  const auto f = [&](double x) { return c0 + x * (c1 + x * (c2 + x * c3)); };
  std::array<double, 4> ends{0.0, 1.0, 1.0, 1.0};
  int n_ends = 1;
  // Stationary points of the cubic: 3 c3 x^2 + 2 c2 x + c1 = 0.
  const double qa = 3.0 * c3, qb = 2.0 * c2, qc = c1;
  std::array<double, 2> stationary{};
  int n_stationary = 0;
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));  // no cancellation
      stationary[n_stationary++] = q / qa;
      if (q != 0.0) stationary[n_stationary++] = qc / q;
    }
  } else if (qb != 0.0) {
    stationary[n_stationary++] = -qc / qb;
  }
  std::sort(stationary.begin(), stationary.begin() + n_stationary);
  for (int k = 0; k < n_stationary; ++k)
    if (stationary[k] > 0.0 && stationary[k] < 1.0) ends[n_ends++] = stationary[k];
  ends[n_ends++] = 1.0;
  int count = 0;
  for (int k = 0; k + 1 < n_ends; ++k) {
    double lo = ends[k], hi = ends[k + 1];
    double f_lo = f(lo);
    const double f_hi = f(hi);
    if (f_lo == 0.0 && lo > 0.0) {
      roots[count++] = lo;
      continue;
    }
    if ((f_lo < 0.0) == (f_hi < 0.0) || f_hi == 0.0) continue;  // no crossing inside (lo, hi)
    for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      const double f_mid = f(mid);
      if ((f_mid < 0.0) == (f_lo < 0.0)) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
    if (count < 3) roots[count++] = 0.5 * (lo + hi);
  }
  return count;
}

}  // namespace

CubicSpline3::CubicSpline3(std::vector<double> knots, std::vector<Segment> segments, bool closed)
    : knots_(std::move(knots)), segments_(std::move(segments)), closed_(closed) {
  assert(knots_.size() == segments_.size() + 1);
  const std::size_t n = segments_.size();
  // Each segment's panels on their own (in parallel), then laid end to end.
  std::vector<std::vector<std::pair<double, double>>> panels(n);  // (end u, length of the panel)
  parallelFor(n, threadsForItems(n), [&](std::size_t i) {
    // p'(h) . p''(h) in the local position u (h = u span): 2 b.c + (6 b.d + 4 c.c) h + 18 c.d h^2 + 18 d.d h^3.
    const Segment& s = segments_[i];
    const double w = segmentSpan(i);
    std::array<double, 3> roots{};
    const int count = cubicRootsInUnit(2.0 * s.b.dot(s.c), (6.0 * s.b.dot(s.d) + 4.0 * s.c.dot(s.c)) * w,
                                       18.0 * s.c.dot(s.d) * w * w, 18.0 * s.d.dot(s.d) * w * w * w, roots);
    std::array<double, 5> cuts{};
    int n_cuts = 0;
    cuts[n_cuts++] = 0.0;
    for (int k = 0; k < count; ++k) cuts[n_cuts++] = roots[k];
    cuts[n_cuts++] = 1.0;
    double rough = 0.0;  // the segment's length by one rule per piece: the scale of the tolerance
    for (int k = 0; k + 1 < n_cuts; ++k) rough += gaussLegendre(i, cuts[k], cuts[k + 1]);
    const double tolerance = 1e-13 * std::max(rough, std::numeric_limits<double>::min());
    // Halve a panel until the rule agrees with itself on the halves (at most 2^30 halvings deep).
    struct Pending {
      double u0, u1, whole;
      int depth;
    };
    std::vector<Pending> stack;
    for (int k = n_cuts - 2; k >= 0; --k) stack.push_back({cuts[k], cuts[k + 1], gaussLegendre(i, cuts[k], cuts[k + 1]), 0});
    while (!stack.empty()) {  // left to right: the stack holds the right halves below the left ones
      const Pending p = stack.back();
      stack.pop_back();
      const double mid = 0.5 * (p.u0 + p.u1);
      const double left = gaussLegendre(i, p.u0, mid), right = gaussLegendre(i, mid, p.u1);
      if (std::abs(left + right - p.whole) <= tolerance || p.depth >= 30 || !(mid > p.u0 && mid < p.u1)) {
        panels[i].emplace_back(mid, left);
        panels[i].emplace_back(p.u1, right);
      } else {
        stack.push_back({mid, p.u1, right, p.depth + 1});
        stack.push_back({p.u0, mid, left, p.depth + 1});
      }
    }
  });
  panel_begin_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) panel_begin_[i + 1] = panel_begin_[i] + panels[i].size();
  panel_end_u_.resize(panel_begin_[n]);
  panel_length_.resize(panel_begin_[n]);
  for (std::size_t i = 0; i < n; ++i) {
    double length = 0.0;
    for (std::size_t k = 0; k < panels[i].size(); ++k) {
      length += panels[i][k].second;
      panel_end_u_[panel_begin_[i] + k] = panels[i][k].first;
      panel_length_[panel_begin_[i] + k] = length;
    }
  }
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

double CubicSpline3::gaussLegendre(std::size_t i, double u0, double u1) const {
  // 8-point Gauss-Legendre nodes and weights on [-1, 1].
  static constexpr std::array<double, 4> kNode{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                               0.9602898564975363};
  static constexpr std::array<double, 4> kWeight{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                                 0.1012285362903763};
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u0 + u1);
  double sum = 0.0;
  for (std::size_t k = 0; k < kNode.size(); ++k)
    sum += kWeight[k] * (derivative(i, mid - half * kNode[k]).norm() + derivative(i, mid + half * kNode[k]).norm());
  return sum * half * segmentSpan(i);
}

double CubicSpline3::arcLength(std::size_t i, double u) const {
  const auto first = panel_end_u_.begin() + static_cast<std::ptrdiff_t>(panel_begin_[i]);
  const auto last = panel_end_u_.begin() + static_cast<std::ptrdiff_t>(panel_begin_[i + 1]);
  if (u >= 1.0) return panel_length_[panel_begin_[i + 1] - 1];
  const auto panel = std::upper_bound(first, last, u);  // the panel that holds u
  if (panel == first) return gaussLegendre(i, 0.0, u);
  const auto k = static_cast<std::size_t>(panel - panel_end_u_.begin());
  return panel_length_[k - 1] + gaussLegendre(i, panel_end_u_[k - 1], u);
}

double CubicSpline3::length() const {
  double total = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) total += arcLength(i);
  return total;
}

}  // namespace spacecurve::curves
