#include "spacecurve/fitting/spline_fitting.h"

#include <cmath>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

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

// The cubic spline with values `values` and second derivatives `second` at the knots.
curves::CubicSpline3 fromSecondDerivatives(const Points3& values, std::vector<double> knots, const Vectors& second,
                                           bool closed) {
  const std::size_t n = values.size(), segments = knots.size() - 1;
  std::vector<curves::CubicSpline3::Segment> coefficients(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    const double h = knots[i + 1] - knots[i];
    const Eigen::Vector3d& m0 = second[i];
    const Eigen::Vector3d& m1 = second[j];
    const Eigen::Vector3d slope = (values[j] - values[i]) / h;
    coefficients[i] = {values[i], slope - h * (2.0 * m0 + m1) / 6.0, 0.5 * m0, (m1 - m0) / (6.0 * h)};
  }
  return curves::CubicSpline3(std::move(knots), std::move(coefficients), closed);
}

// Solves the symmetric positive definite pentadiagonal system (d0 main, d1 first, d2 second off-diagonal)
// by banded Cholesky, for three right-hand sides at once.
Vectors solvePentadiagonal(std::vector<double> d0, std::vector<double> d1, std::vector<double> d2, Vectors rhs) {
  const std::size_t m = d0.size();
  // L with unit diagonal: A = L D L^T; l1[i] = L(i+1, i), l2[i] = L(i+2, i).
  std::vector<double> diag(m), l1(m, 0.0), l2(m, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    double dii = d0[i];
    if (i >= 1) dii -= l1[i - 1] * l1[i - 1] * diag[i - 1];
    if (i >= 2) dii -= l2[i - 2] * l2[i - 2] * diag[i - 2];
    diag[i] = dii;
    if (i + 1 < m) {
      double a = d1[i];
      if (i >= 1) a -= l2[i - 1] * l1[i - 1] * diag[i - 1];
      l1[i] = a / dii;
    }
    if (i + 2 < m) l2[i] = d2[i] / dii;
  }
  for (std::size_t i = 0; i < m; ++i) {  // forward: L z = rhs
    if (i >= 1) rhs[i] -= l1[i - 1] * rhs[i - 1];
    if (i >= 2) rhs[i] -= l2[i - 2] * rhs[i - 2];
  }
  for (std::size_t i = 0; i < m; ++i) rhs[i] /= diag[i];
  for (std::size_t i = m; i-- > 0;) {  // backward: L^T x = z
    if (i + 1 < m) rhs[i] -= l1[i] * rhs[i + 1];
    if (i + 2 < m) rhs[i] -= l2[i] * rhs[i + 2];
  }
  return rhs;
}

// Reinsch's smoothing spline for one lambda: values f and interior second derivatives gamma.
struct Smoothed {
  Points3 values;
  Vectors second;
  double deviation = 0.0;
};

Smoothed smoothFor(const Points3& y, const std::vector<double>& h, double lambda) {
  const std::size_t n = y.size(), m = n - 2;
  // Q (n x m): column j (interior knot j + 1) has 1/h_j, -1/h_j - 1/h_{j+1}, 1/h_{j+1} at rows j, j+1, j+2.
  const auto qa = [&](std::size_t j) { return 1.0 / h[j]; };
  const auto qb = [&](std::size_t j) { return -1.0 / h[j] - 1.0 / h[j + 1]; };
  const auto qc = [&](std::size_t j) { return 1.0 / h[j + 1]; };
  std::vector<double> d0(m), d1(m, 0.0), d2(m, 0.0);
  Vectors rhs(m);
  for (std::size_t j = 0; j < m; ++j) {
    d0[j] = (h[j] + h[j + 1]) / 3.0 + lambda * (qa(j) * qa(j) + qb(j) * qb(j) + qc(j) * qc(j));
    if (j + 1 < m) d1[j] = h[j + 1] / 6.0 + lambda * (qb(j) * qa(j + 1) + qc(j) * qb(j + 1));
    if (j + 2 < m) d2[j] = lambda * qc(j) * qa(j + 2);
    rhs[j] = qa(j) * y[j] + qb(j) * y[j + 1] + qc(j) * y[j + 2];
  }
  const Vectors gamma = solvePentadiagonal(d0, d1, d2, rhs);
  Smoothed out;
  out.values = y;
  for (std::size_t j = 0; j < m; ++j) {  // f = y - lambda Q gamma
    out.values[j] -= lambda * qa(j) * gamma[j];
    out.values[j + 1] -= lambda * qb(j) * gamma[j];
    out.values[j + 2] -= lambda * qc(j) * gamma[j];
  }
  out.second.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t j = 0; j < m; ++j) out.second[j + 1] = gamma[j];
  for (std::size_t i = 0; i < n; ++i) out.deviation = std::max(out.deviation, (out.values[i] - y[i]).norm());
  return out;
}

// The periodic version: n knots, n segments, every index cyclic; solved by sparse LDL^T.
Smoothed smoothClosedFor(const Points3& y, const std::vector<double>& h, double lambda) {
  const std::size_t n = y.size();
  const auto at = [n](std::size_t i, std::ptrdiff_t d) { return (i + n + static_cast<std::size_t>(d + static_cast<std::ptrdiff_t>(n))) % n; };
  std::vector<Eigen::Triplet<double>> q_entries, r_entries;
  for (std::size_t j = 0; j < n; ++j) {  // column j of Q: rows j-1, j, j+1
    const double hp = h[at(j, -1)], hj = h[j];
    q_entries.emplace_back(static_cast<int>(at(j, -1)), static_cast<int>(j), 1.0 / hp);
    q_entries.emplace_back(static_cast<int>(j), static_cast<int>(j), -1.0 / hp - 1.0 / hj);
    q_entries.emplace_back(static_cast<int>(at(j, 1)), static_cast<int>(j), 1.0 / hj);
    r_entries.emplace_back(static_cast<int>(j), static_cast<int>(j), (hp + hj) / 3.0);
    r_entries.emplace_back(static_cast<int>(j), static_cast<int>(at(j, 1)), hj / 6.0);
    r_entries.emplace_back(static_cast<int>(at(j, 1)), static_cast<int>(j), hj / 6.0);
  }
  const int size = static_cast<int>(n);
  Eigen::SparseMatrix<double> q(size, size), r(size, size);
  q.setFromTriplets(q_entries.begin(), q_entries.end());
  r.setFromTriplets(r_entries.begin(), r_entries.end());
  const Eigen::SparseMatrix<double> a = r + lambda * Eigen::SparseMatrix<double>(q.transpose() * q);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  Eigen::MatrixX3d values(size, 3);
  for (int i = 0; i < size; ++i) values.row(i) = y[static_cast<std::size_t>(i)].transpose();
  const Eigen::MatrixX3d gamma = solver.solve(Eigen::MatrixX3d(q.transpose() * values));
  const Eigen::MatrixX3d f = values - lambda * (q * gamma);
  Smoothed out;
  for (int i = 0; i < size; ++i) {
    out.values.push_back(f.row(i).transpose());
    out.second.push_back(gamma.row(i).transpose());
    out.deviation = std::max(out.deviation, (f.row(i) - values.row(i)).norm());
  }
  return out;
}

std::vector<double> movingAverageChord(const Points3& points) {
  const std::size_t n = points.size();
  constexpr std::size_t kHalf = 3;
  Points3 mean(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= kHalf ? i - kHalf : 0, hi = std::min(n - 1, i + kHalf);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = lo; k <= hi; ++k) sum += points[k];
    mean[i] = sum / static_cast<double>(hi - lo + 1);
  }
  std::vector<double> t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + (mean[i] - mean[i - 1]).norm();
  return t;
}

}  // namespace

curves::CubicSpline3 smoothingSpline(const Points3& points, double tolerance, const std::vector<double>* parameter,
                                     bool closed) {
  if (!(tolerance > 0.0)) throw ConfigError("smoothing tolerance must be > 0");
  const std::size_t n = points.size();
  if (n < (closed ? 4u : 3u)) throw DataError("a smoothing spline needs at least " + std::string(closed ? "4" : "3") + " samples, got " + std::to_string(n));
  if (parameter && parameter->size() != n) throw ConfigError("smoothing spline: one parameter per sample");
  std::vector<double> t;
  if (closed) {  // chord length around the loop, the closing chord included
    t.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) t[i + 1] = t[i] + (points[(i + 1) % n] - points[i]).norm();
  } else {
    t = parameter ? *parameter : movingAverageChord(points);
  }
  const double span = t.back() - t.front();
  if (!(span > 0.0)) throw DataError("smoothing spline: the samples do not advance along a curve");
  for (std::size_t i = 1; i < t.size(); ++i) t[i] = std::max(t[i], t[i - 1] + 1e-9 * span);  // strictly increasing
  std::vector<double> h(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) h[i] = t[i + 1] - t[i];
  const auto smooth = [&](double lambda) { return closed ? smoothClosedFor(points, h, lambda) : smoothFor(points, h, lambda); };
  // Largest lambda whose deviation stays within the tolerance. The deviation grows with lambda (0 at
  // lambda = 0, interpolation): find a feasible and an infeasible lambda by decades, then bisect in log.
  const double mean_h = span / static_cast<double>(n - 1);
  double feasible = 0.0, infeasible = 1e-6 * mean_h * mean_h * mean_h;
  Smoothed best;
  bool found = false;
  for (int k = 0; k < 60; ++k) {
    Smoothed s = smooth(infeasible);
    if (s.deviation > tolerance) {
      if (found) break;
      infeasible /= 1e3;  // too smooth already: look lower
      continue;
    }
    feasible = infeasible;
    best = std::move(s);
    found = true;
    infeasible *= 10.0;
  }
  if (!found) return interpolateSpline(points, {Parameterization::kChordLength, closed});
  for (int k = 0; k < 40 && infeasible / feasible > 1.01; ++k) {
    const double mid = std::sqrt(feasible * infeasible);
    Smoothed s = smooth(mid);
    if (s.deviation <= tolerance) {
      feasible = mid;
      best = std::move(s);
    } else {
      infeasible = mid;
    }
  }
  return fromSecondDerivatives(best.values, std::move(t), best.second, closed);
}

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

  return fromSecondDerivatives(points, std::move(knots), second, closed);
}

}  // namespace spacecurve::fitting
