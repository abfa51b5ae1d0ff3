#include "spacecurve/fitting/spline_fitting.h"

#include <cmath>
#include <vector>

#include "spacecurve/common/error.h"

namespace spacecurve::fitting {
namespace {

using Vectors = std::vector<Eigen::Vector3d>;

// Thomas algorithm: sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i].
Vectors solveTridiagonal(const std::vector<double>& sub, std::vector<double> diag, const std::vector<double>& super,
                         Vectors rhs) {
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * super[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  Vectors x(n);
  x[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] - super[i] * x[i + 1]) / diag[i];
  return x;
}

// Cyclic tridiagonal (corners: A[0][n-1] = sub[0], A[n-1][0] = super[n-1]) by Sherman-Morrison.
Vectors solveCyclic(const std::vector<double>& sub, std::vector<double> diag, const std::vector<double>& super,
                    const Vectors& rhs) {
  const std::size_t n = diag.size();
  const double beta = sub[0], alpha = super[n - 1], gamma = -diag[0];
  diag[0] -= gamma;
  diag[n - 1] -= alpha * beta / gamma;
  const Vectors x = solveTridiagonal(sub, diag, super, rhs);
  Vectors u(n, Eigen::Vector3d::Zero());
  u[0].setConstant(gamma);
  u[n - 1].setConstant(alpha);
  const Vectors z = solveTridiagonal(sub, diag, super, u);  // same solve for each coordinate
  Vectors out(n);
  const Eigen::Vector3d fact = (x[0] + beta * x[n - 1] / gamma).cwiseQuotient(
      Eigen::Vector3d::Ones() + z[0] + beta * z[n - 1] / gamma);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i] - fact.cwiseProduct(z[i]);
  return out;
}

double exponentOf(Parameterization p) {
  switch (p) {
    case Parameterization::kCentripetal: return 0.5;
    case Parameterization::kChordLength: return 1.0;
    default: return 0.0;
  }
}

}  // namespace

Parameterization parseParameterization(const std::string& name) {
  if (name == "centripetal") return Parameterization::kCentripetal;
  if (name == "chord") return Parameterization::kChordLength;
  if (name == "uniform") return Parameterization::kUniform;
  throw ConfigError("parameterization '" + name + "': expected centripetal, chord or uniform");
}

const char* toString(Parameterization p) {
  switch (p) {
    case Parameterization::kCentripetal: return "centripetal";
    case Parameterization::kChordLength: return "chord";
    default: return "uniform";
  }
}

curves::CubicSpline3 interpolateSpline(const Points3& points, const SplineFittingConfig& config) {
  const std::size_t n = points.size();
  const bool closed = config.closed;
  if (n < (closed ? 3u : 2u))
    throw DataError("a " + std::string(closed ? "closed" : "open") + " spline needs at least " +
                    (closed ? "3" : "2") + " points, got " + std::to_string(n));
  const std::size_t segments = closed ? n : n - 1;
  const auto next = [&](std::size_t i) { return (i + 1) % n; };

  std::vector<double> knots(segments + 1, 0.0), h(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const double chord = (points[next(i)] - points[i]).norm();
    if (!(chord > 0.0))
      throw DataError("targets " + std::to_string(i) + " and " + std::to_string(next(i)) +
                      " of the ordered curve coincide; a spline cannot pass through both");
    h[i] = std::pow(chord, exponentOf(config.parameterization));
    knots[i + 1] = knots[i] + h[i];
  }
  Vectors slope(segments);  // Delta_i = (p_{i+1} - p_i) / h_i
  for (std::size_t i = 0; i < segments; ++i) slope[i] = (points[next(i)] - points[i]) / h[i];

  // Second derivatives M at the knots: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
  //                                      = 6 (Delta_i - Delta_{i-1}).
  Vectors second(n, Eigen::Vector3d::Zero());
  if (closed) {
    std::vector<double> sub(n), diag(n), super(n);
    Vectors rhs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t prev = (i + n - 1) % n;
      sub[i] = h[prev];
      diag[i] = 2.0 * (h[prev] + h[i]);
      super[i] = h[i];
      rhs[i] = 6.0 * (slope[i] - slope[prev]);
    }
    second = solveCyclic(sub, diag, super, rhs);
  } else if (n > 2) {
    const std::size_t m = n - 2;  // interior knots; natural ends M_0 = M_{n-1} = 0
    std::vector<double> sub(m), diag(m), super(m);
    Vectors rhs(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = k + 1;
      sub[k] = h[i - 1];
      diag[k] = 2.0 * (h[i - 1] + h[i]);
      super[k] = h[i];
      rhs[k] = 6.0 * (slope[i] - slope[i - 1]);
    }
    const Vectors interior = solveTridiagonal(sub, diag, super, rhs);
    for (std::size_t k = 0; k < m; ++k) second[k + 1] = interior[k];
  }

  std::vector<curves::CubicSpline3::Segment> coefficients(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector3d& m0 = second[i];
    const Eigen::Vector3d& m1 = second[next(i)];
    coefficients[i] = {points[i], slope[i] - h[i] * (2.0 * m0 + m1) / 6.0, 0.5 * m0, (m1 - m0) / (6.0 * h[i])};
  }
  return curves::CubicSpline3(std::move(knots), std::move(coefficients), closed);
}

}  // namespace spacecurve::fitting
