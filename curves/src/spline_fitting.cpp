#include "spacecurve/curves/spline_fitting.h"

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "spacecurve/common/parallel.h"

namespace spacecurve::curves {
namespace {

using Vectors = std::vector<Eigen::Vector3d>;

// Thomas algorithm: sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i].
Vectors solveTridiagonal(const std::vector<double>& sub, std::vector<double> diag,
                         const std::vector<double>& super, Vectors rhs) {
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
Vectors solveCyclic(const std::vector<double>& sub, std::vector<double> diag,
                    const std::vector<double>& super, const Vectors& rhs) {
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
  const Eigen::Vector3d fact = (x[0] + beta * x[n - 1] / gamma)
                                   .cwiseQuotient(Eigen::Vector3d::Ones() + z[0] + beta * z[n - 1] / gamma);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i] - fact.cwiseProduct(z[i]);
  return out;
}

// The continuity equations of M' at the interior knots 1..n-2 (rows k = i - 1):
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i - slope_{i-1}),
// shared by the natural and the not-a-knot ends, which differ only in what they fold into rows 0 and m-1.
struct InteriorSystem {
  std::vector<double> sub, diag, super;
  Vectors rhs;
};
InteriorSystem interiorSystem(const std::vector<double>& h, const Vectors& slope) {
  const std::size_t m = h.size() - 1;
  InteriorSystem s{std::vector<double>(m), std::vector<double>(m), std::vector<double>(m), Vectors(m)};
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k + 1;
    s.sub[k] = h[i - 1];
    s.diag[k] = 2.0 * (h[i - 1] + h[i]);
    s.super[k] = h[i];
    s.rhs[k] = 6.0 * (slope[i] - slope[i - 1]);
  }
  return s;
}

// Not-a-knot ends: M_0 and M_{n-1} follow from the continuity of M' at knots 1 and n-2,
//   h_1 M_0 - (h_0 + h_1) M_1 + h_0 M_2 = 0   (and mirrored at the other end),
// and are eliminated from the first and last interior equations, which keeps the system tridiagonal.
// Three points: the parabola through them (M constant); the system needs four.
Vectors notAKnotSecondDerivatives(const std::vector<double>& h, const Vectors& slope) {
  const std::size_t n = h.size() + 1;
  Vectors second(n, Eigen::Vector3d::Zero());
  if (n == 3) {
    second.assign(3, 6.0 * (slope[1] - slope[0]) / (3.0 * (h[0] + h[1])));
    return second;
  }
  const std::size_t m = n - 2;
  auto [sub, diag, super, rhs] = interiorSystem(h, slope);
  // M_0 = ((h_0 + h_1) M_1 - h_0 M_2) / h_1 into row 1 (k = 0).
  diag[0] += h[0] * (h[0] + h[1]) / h[1];
  super[0] -= h[0] * h[0] / h[1];
  // M_{n-1} = ((h_{n-2} + h_{n-3}) M_{n-2} - h_{n-2} M_{n-3}) / h_{n-3} into row n-2 (k = m - 1).
  const double a = h[n - 3], b = h[n - 2];
  diag[m - 1] += b * (a + b) / a;
  sub[m - 1] -= b * b / a;
  const Vectors interior = solveTridiagonal(sub, diag, super, rhs);
  for (std::size_t k = 0; k < m; ++k) second[k + 1] = interior[k];
  second[0] = ((h[0] + h[1]) * second[1] - h[0] * second[2]) / h[1];
  second[n - 1] = ((a + b) * second[n - 2] - b * second[n - 3]) / a;
  return second;
}

double exponentOf(Parameterization p) {
  switch (p) {
    case Parameterization::kCentripetal:
      return 0.5;
    case Parameterization::kChordLength:
      return 1.0;
    default:
      return 0.0;
  }
}

// The cubic spline with values `values` and second derivatives `second` at the knots.
curves::CubicSpline3 fromSecondDerivatives(const Points3& values, std::vector<double> knots,
                                           const Vectors& second, bool closed) {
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

// Reinsch's smoothing spline for one lambda: values f and second derivatives gamma at the knots.
struct Smoothed {
  Points3 values;
  Vectors second;
  double deviation = 0.0, rms = 0.0;
  double lambda = 0.0;
};

// Reinsch (1967), open ends: minimising sum |y_i - f_i|^2 + lambda * integral |f''|^2 gives
// (R + lambda Q^T Q) gamma = Q^T y for the interior second derivatives gamma, f = y - lambda Q gamma,
// where Q (n x m, m = n - 2) has 1/h_j, -1/h_j - 1/h_{j+1}, 1/h_{j+1} at rows j, j+1, j+2 of column j
// and R is tridiagonal ((h_j + h_{j+1}) / 3 on the diagonal, h_{j+1} / 6 beside it). The matrix is
// symmetric positive definite and pentadiagonal: one banded L D L^T sweep down, one back up, in which the
// deviation max_i |f_i - y_i| is taken as well; no matrix is stored. What does not depend on lambda
// (1/h, Q^T y) is computed once for the whole search over lambda.
class OpenReinsch {
 public:
  OpenReinsch(const Points3& y, const std::vector<double>& h) : y_(y), h_(h), inv_(h.size()) {
    const std::size_t m = y.size() - 2;
    for (std::size_t i = 0; i < h.size(); ++i) inv_[i] = 1.0 / h[i];
    rhs_.resize(m);
    for (std::size_t j = 0; j < m; ++j) rhs_[j] = qa(j) * y[j] + qb(j) * y[j + 1] + qc(j) * y[j + 2];
  }

  /// max_i |f_i - y_i| for `lambda`. `next` is the lambda the search will most likely ask for next: with
  /// two threads (and 262,144 samples or more) it is solved alongside, and the next call finds it done. A
  /// solve is the same arithmetic on either thread, so the search and its result do not depend on the thread
  /// count.
  double deviation(double lambda, double next) {
    for (const Trial& t : trials_)
      if (t.lambda == lambda) return measure(t);
    if (resolveThreads(0) > 1 &&
        rhs_.size() >= kMinParallelItems) {  // smaller: regions cost more than they save
#pragma omp parallel sections num_threads(2)
      {
#pragma omp section
        solve(trials_[0], lambda);
#pragma omp section
        solve(trials_[1], next);
      }
    } else {
      solve(trials_[0], lambda);
    }
    return measure(trials_[0]);
  }

  /// Measure max(rms / rms_limit, largest / max_limit) instead of the largest deviation.
  void measureAgainst(double rms_limit, double max_limit) {
    rms_limit_ = rms_limit;
    max_limit_ = max_limit;
  }

  /// Keeps the solution for `lambda` (the last one asked for) as the best one.
  void keep(double lambda) {
    for (Trial& t : trials_)
      if (t.lambda == lambda) {
        best_.swap(t.gamma);
        best_lambda_ = lambda;
        t.lambda = -1.0;  // its buffer now holds the previous best
        return;
      }
  }

  /// The values and second derivatives of the kept solution.
  Smoothed kept() const {
    const std::size_t n = y_.size();
    Smoothed out;
    out.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.values[i] = value(best_lambda_, best_, i);
    out.second.assign(n, Eigen::Vector3d::Zero());
    for (std::size_t j = 0; j < best_.size(); ++j) out.second[j + 1] = best_[j];
    return out;
  }

 private:
  struct Trial {
    double lambda = -1.0, deviation = 0.0, rms = 0.0;
    std::vector<double> l1, l2;  // L(i+1, i), L(i+2, i)
    Vectors gamma;               // D^-1 z, then (back substitution in place) the solution
  };

  void solve(Trial& t, double lambda) const {
    const std::size_t m = rhs_.size();
    t.l1.resize(m);
    t.l2.resize(m);
    t.gamma.resize(m);
    double diag_1 = 0.0, diag_2 = 0.0;  // D at i - 1, i - 2
    Eigen::Vector3d z_1 = Eigen::Vector3d::Zero(),
                    z_2 = Eigen::Vector3d::Zero();  // L z = Q^T y at i - 1, i - 2
    for (std::size_t i = 0; i < m; ++i) {           // factorisation and forward substitution together
      double dii = (h_[i] + h_[i + 1]) / 3.0 + lambda * (qa(i) * qa(i) + qb(i) * qb(i) + qc(i) * qc(i));
      if (i >= 1) dii -= t.l1[i - 1] * t.l1[i - 1] * diag_1;
      if (i >= 2) dii -= t.l2[i - 2] * t.l2[i - 2] * diag_2;
      if (i + 1 < m) {
        double a = h_[i + 1] / 6.0 + lambda * (qb(i) * qa(i + 1) + qc(i) * qb(i + 1));
        if (i >= 1) a -= t.l2[i - 1] * t.l1[i - 1] * diag_1;
        t.l1[i] = a / dii;
      }
      if (i + 2 < m) t.l2[i] = lambda * qc(i) * qa(i + 2) / dii;
      Eigen::Vector3d z = rhs_[i];
      if (i >= 1) z -= t.l1[i - 1] * z_1;
      if (i >= 2) z -= t.l2[i - 2] * z_2;
      t.gamma[i] = z;
      t.gamma[i] /= dii;
      z_2 = z_1;
      z_1 = z;
      diag_2 = diag_1;
      diag_1 = dii;
    }
    // Back substitution in place, L^T gamma = D^-1 z; f_{i+2} is complete once gamma_i is known. The
    // largest squared deviation, then one square root (monotone: the same as the largest deviation).
    double worst = 0.0, total = 0.0;
    Vectors& g = t.gamma;
    for (std::size_t i = m; i-- > 0;) {
      if (i + 1 < m) g[i] -= t.l1[i] * g[i + 1];
      if (i + 2 < m) g[i] -= t.l2[i] * g[i + 2];
      const double d2 = (value(lambda, g, i + 2) - y_[i + 2]).squaredNorm();
      worst = std::max(worst, d2);
      total += d2;
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const double d2 = (value(lambda, g, i) - y_[i]).squaredNorm();
      worst = std::max(worst, d2);
      total += d2;
    }
    t.deviation = std::sqrt(worst);
    t.rms = std::sqrt(total / static_cast<double>(y_.size()));
    t.lambda = lambda;
  }

  double qa(std::size_t j) const { return inv_[j]; }
  double qb(std::size_t j) const { return -inv_[j] - inv_[j + 1]; }
  double qc(std::size_t j) const { return inv_[j + 1]; }
  // f_i = y_i - lambda (Q gamma)_i, the terms of columns i - 2, i - 1, i in that order.
  Eigen::Vector3d value(double lambda, const Vectors& gamma, std::size_t i) const {
    const std::size_t m = gamma.size();
    Eigen::Vector3d f = y_[i];
    if (i >= 2 && i - 2 < m) f -= lambda * qc(i - 2) * gamma[i - 2];
    if (i >= 1 && i - 1 < m) f -= lambda * qb(i - 1) * gamma[i - 1];
    if (i < m) f -= lambda * qa(i) * gamma[i];
    return f;
  }

  const Points3& y_;
  const std::vector<double>& h_;
  std::vector<double> inv_;
  Vectors rhs_, best_;
  std::array<Trial, 2> trials_;  // the last solve and its guess
  double best_lambda_ = 0.0;
  double rms_limit_ = 0.0, max_limit_ = 0.0;  // 0: the largest deviation itself
  double measure(const Trial& t) const {
    return rms_limit_ > 0.0 ? std::max(t.rms / rms_limit_, t.deviation / max_limit_) : t.deviation;
  }
};

}  // namespace

namespace detail {

// The periodic version: n knots, n segments, every index cyclic; (R + lambda Q^T Q) factorised once by
// sparse LDL^T, then applied to any values (one fit, or many columns of the smoother).
struct ClosedSmoother {
  ClosedSmoother(const std::vector<double>& h, double lambda_)
      : lambda(lambda_), size(static_cast<int>(h.size())) {
    const std::size_t n = h.size();
    const auto at = [n](std::size_t i, std::ptrdiff_t d) {
      return (i + n + static_cast<std::size_t>(d + static_cast<std::ptrdiff_t>(n))) % n;
    };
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
    q.resize(size, size);
    Eigen::SparseMatrix<double> r(size, size);
    q.setFromTriplets(q_entries.begin(), q_entries.end());
    r.setFromTriplets(r_entries.begin(), r_entries.end());
    solver.compute(r + lambda * Eigen::SparseMatrix<double>(q.transpose() * q));
  }

  Smoothed apply(const Points3& y) const {
    Eigen::MatrixX3d values(size, 3);
    for (int i = 0; i < size; ++i) values.row(i) = y[static_cast<std::size_t>(i)].transpose();
    const Eigen::MatrixX3d gamma = solver.solve(Eigen::MatrixX3d(q.transpose() * values));
    const Eigen::MatrixX3d f = values - lambda * (q * gamma);
    Smoothed out;
    double total = 0.0;
    for (int i = 0; i < size; ++i) {
      out.values.push_back(f.row(i).transpose());
      out.second.push_back(gamma.row(i).transpose());
      out.deviation = std::max(out.deviation, (f.row(i) - values.row(i)).norm());
      total += (f.row(i) - values.row(i)).squaredNorm();
    }
    out.rms = std::sqrt(total / size);
    return out;
  }

  double lambda;
  int size;
  Eigen::SparseMatrix<double> q;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
};

}  // namespace detail

namespace {

Smoothed smoothClosedFor(const Points3& y, const std::vector<double>& h, double lambda) {
  return detail::ClosedSmoother(h, lambda).apply(y);
}

// The closed system as a solver for largestFeasible.
class ClosedReinsch {
 public:
  ClosedReinsch(const Points3& y, const std::vector<double>& h) : y_(y), h_(h) {}
  double deviation(double lambda, double /*next*/) {
    current_ = smoothClosedFor(y_, h_, lambda);
    return rms_limit_ > 0.0 ? std::max(current_.rms / rms_limit_, current_.deviation / max_limit_)
                            : current_.deviation;
  }
  void keep(double) { best_ = std::move(current_); }
  Smoothed kept() const { return best_; }
  void measureAgainst(double rms_limit, double max_limit) {
    rms_limit_ = rms_limit;
    max_limit_ = max_limit;
  }

 private:
  const Points3& y_;
  const std::vector<double>& h_;
  Smoothed current_, best_;
  double rms_limit_ = 0.0, max_limit_ = 0.0;
};

// The solution for the largest lambda whose deviation stays within `tolerance`; none when even the
// smallest lambda tried deviates more. The deviation grows with lambda (0 at lambda = 0, interpolation):
// find a feasible and an infeasible lambda by decades, then bisect in log to 1 %.
template <class Solver>
std::optional<Smoothed> largestFeasible(Solver& solver, double tolerance, double mean_h) {
  double feasible = 0.0, infeasible = 1e-6 * mean_h * mean_h * mean_h;
  bool found = false;
  for (int k = 0; k < 60; ++k) {
    if (solver.deviation(infeasible, 10.0 * infeasible) > tolerance) {  // guess: feasible, the next decade
      if (found) break;
      infeasible /= 1e3;  // too smooth already: look lower
      continue;
    }
    feasible = infeasible;
    solver.keep(feasible);
    found = true;
    infeasible *= 10.0;
  }
  if (!found) return std::nullopt;
  for (int k = 0; k < 40 && infeasible / feasible > 1.01; ++k) {
    const double mid = std::sqrt(feasible * infeasible);
    if (solver.deviation(mid, std::sqrt(mid * infeasible)) <=
        tolerance) {  // guess: feasible, the next midpoint
      feasible = mid;
      solver.keep(mid);
    } else {
      infeasible = mid;
    }
  }
  Smoothed best = solver.kept();
  best.lambda = feasible;
  return best;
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

// sqrt((H^2)_ii) of the smoother f = H y for each target: how much of the noise of the targets is left in
// f_i (its standard deviation over sigma). H is symmetric, so column i of H (the smoothed unit impulse
// e_i) gives it. One solve per target, O(n^2): up to kMaxNoiseGainTargets; beyond, 0 (dense targets,
// where the smoothing averages many and the gain is small).
constexpr std::size_t kMaxNoiseGainTargets = 4000;

std::vector<double> noiseGain(const Smoother& smoother) {
  const std::size_t n = smoother.targets();
  std::vector<double> gain(n, 0.0);
  if (n > kMaxNoiseGainTargets) return gain;
  parallelFor(n, threadsForItems(n * n / 16), [&](std::size_t i) {
    double sum = 0.0;
    for (const auto& c : smoother.column(i)) sum += c.x() * c.x();
    gain[i] = std::sqrt(sum);
  });
  return gain;
}

// The smoothing's systematic offset at each target (where it cuts a bend): the residuals y - f smoothed
// again with the same weight, H (y - f) = H (I - H) y, in which their noise mostly averages out and the
// bend's share stays. The noise left (standard deviation at most sigma / 4 per coordinate: the eigenvalues
// of H (I - H) are mu (1 - mu) <= 1/4) is kept in: the estimate errs on the safe side.
Points3 smoothingBias(const Points3& y, const Points3& f, const Smoother& smoother) {
  Points3 residual(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) residual[i] = y[i] - f[i];
  return smoother.smooth(residual);
}

// The C2 cubic through `points` with knots `knots` and spans h_i = knots[i + 1] - knots[i] (given, so that
// interpolateSpline's knots stay the sums of its chords' powers bit for bit).
curves::CubicSpline3 interpolateWithSpans(const Points3& points, std::vector<double> knots,
                                          const std::vector<double>& h, const SplineFittingConfig& config) {
  const std::size_t n = points.size();
  const bool closed = config.closed;
  const std::size_t segments = h.size();
  const auto next = [&](std::size_t i) { return (i + 1) % n; };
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
  } else if (n > 2 && config.end_condition == EndCondition::kNotAKnot) {
    second = notAKnotSecondDerivatives(h, slope);
  } else if (n > 2) {
    const std::size_t m = n - 2;  // interior knots; natural ends M_0 = M_{n-1} = 0
    const InteriorSystem sys = interiorSystem(h, slope);
    const Vectors interior = solveTridiagonal(sys.sub, sys.diag, sys.super, sys.rhs);
    for (std::size_t k = 0; k < m; ++k) second[k + 1] = interior[k];
  }
  return fromSecondDerivatives(points, std::move(knots), second, closed);
}

}  // namespace

Smoother::Smoother(std::vector<double> spans, double lambda, bool closed)
    : spans_(std::move(spans)), lambda_(lambda), closed_(closed) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw ConfigError("smoother: lambda must be finite and >= 0, got " + std::to_string(lambda));
  if (lambda > 0.0 && spans_.size() < (closed ? 4u : 2u))
    throw ConfigError("smoother: a smoothing needs at least " + std::string(closed ? "4" : "3") +
                      " targets, got " + std::to_string(targets()));
  if (lambda > 0.0 && closed) closed_system_ = std::make_shared<const detail::ClosedSmoother>(spans_, lambda);
}

std::size_t Smoother::targets() const { return closed_ ? spans_.size() : spans_.size() + 1; }

Points3 Smoother::smooth(const Points3& y) const {
  if (y.size() != targets())
    throw ConfigError("smoother: " + std::to_string(targets()) + " values expected, got " +
                      std::to_string(y.size()));
  if (!(lambda_ > 0.0)) return y;
  if (closed_system_) return closed_system_->apply(y).values;
  OpenReinsch solver(y, spans_);
  solver.deviation(lambda_, lambda_);
  solver.keep(lambda_);
  return solver.kept().values;
}

Points3 Smoother::column(std::size_t i) const {
  const std::size_t n = targets();
  if (i >= n)
    throw ConfigError("smoother: target " + std::to_string(i) + " is out of range (" + std::to_string(n) +
                      " targets)");
  Points3 impulse(n, Eigen::Vector3d::Zero());
  impulse[i].x() = 1.0;
  return smooth(impulse);
}

curves::CubicSpline3 smoothingSpline(const Points3& points, double tolerance,
                                     const std::vector<double>* parameter, bool closed) {
  if (!(tolerance > 0.0)) throw ConfigError("smoothing tolerance must be > 0");
  const std::size_t n = points.size();
  if (n < (closed ? 4u : 3u))
    throw DataError("a smoothing spline needs at least " + std::string(closed ? "4" : "3") +
                    " samples, got " + std::to_string(n));
  if (parameter && !closed && parameter->size() != n)
    throw ConfigError("smoothing spline: one parameter per sample");
  std::vector<double> t;
  if (closed && parameter && parameter->size() == n + 1) {  // the closing knot given too (knotParameter)
    t = *parameter;
  } else if (closed) {  // chord length around the loop, the closing chord included
    t.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) t[i + 1] = t[i] + (points[(i + 1) % n] - points[i]).norm();
  } else {
    t = parameter ? *parameter : movingAverageChord(points);
  }
  const double span = t.back() - t.front();
  if (!(span > 0.0)) throw DataError("smoothing spline: the samples do not advance along a curve");
  for (std::size_t i = 1; i < t.size(); ++i)
    t[i] = std::max(t[i], t[i - 1] + 1e-9 * span);  // strictly increasing
  std::vector<double> h(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) h[i] = t[i + 1] - t[i];
  const double mean_h = span / static_cast<double>(n - 1);
  std::optional<Smoothed> best;
  if (closed) {
    ClosedReinsch solver(points, h);
    best = largestFeasible(solver, tolerance, mean_h);
  } else {
    OpenReinsch solver(points, h);
    best = largestFeasible(solver, tolerance, mean_h);
  }
  if (!best) return interpolateSpline(points, {Parameterization::kChordLength, closed});
  return fromSecondDerivatives(best->values, std::move(t), best->second, closed);
}

SmoothedTargets smoothForNoise(const Points3& points, double sigma, bool closed, double dimensions,
                               double max_sigmas) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) throw ConfigError("noise sigma must be finite and >= 0");
  if (!(dimensions > 0.0) || !(max_sigmas > 0.0))
    throw ConfigError("noise dimensions and max sigmas must be > 0");
  SmoothedTargets out;
  out.points = points;
  const std::size_t n = points.size();
  if (!(sigma > 0.0) || n < 4) return out;
  std::vector<double> t(closed ? n + 1 : n, 0.0);  // chord length (around the loop when closed)
  for (std::size_t i = 0; i + 1 < t.size(); ++i) t[i + 1] = t[i] + (points[(i + 1) % n] - points[i]).norm();
  const double span = t.back();
  if (!(span > 0.0)) return out;
  for (std::size_t i = 1; i < t.size(); ++i)
    t[i] = std::max(t[i], t[i - 1] + 1e-9 * span);  // strictly increasing
  std::vector<double> h(t.size() - 1);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) h[i] = t[i + 1] - t[i];
  const double mean_h = span / static_cast<double>(h.size());
  const double rms = std::sqrt(dimensions) * sigma, largest = max_sigmas * sigma;
  std::optional<Smoothed> best;
  if (closed) {
    ClosedReinsch solver(points, h);
    solver.measureAgainst(rms, largest);
    best = largestFeasible(solver, 1.0, mean_h);
  } else {
    OpenReinsch solver(points, h);
    solver.measureAgainst(rms, largest);
    best = largestFeasible(solver, 1.0, mean_h);
  }
  if (!best) return out;
  out.points = std::move(best->values);
  out.lambda = best->lambda;
  out.smoother = std::make_shared<const Smoother>(h, best->lambda, closed);  // one factorisation
  out.noise_gain = noiseGain(*out.smoother);
  out.bias_offsets = smoothingBias(points, out.points, *out.smoother);
  for (const Eigen::Vector3d& b : out.bias_offsets) out.bias.push_back(b.norm());
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (out.points[i] - points[i]).norm();
    out.max_deviation = std::max(out.max_deviation, d);
    total += d * d;
  }
  out.rms_deviation = std::sqrt(total / static_cast<double>(n));
  return out;
}

EndCondition parseEndCondition(const std::string& name) {
  if (name == "not-a-knot") return EndCondition::kNotAKnot;
  if (name == "natural") return EndCondition::kNatural;
  throw ConfigError("end condition " + echoed(name) + ": expected not-a-knot or natural");
}

const char* toString(EndCondition e) { return e == EndCondition::kNatural ? "natural" : "not-a-knot"; }

std::vector<double> knotParameter(const Points3& points, Parameterization p, bool closed) {
  const std::size_t n = points.size();
  if (n == 0) return {};
  const std::size_t segments = closed ? n : n - 1;
  std::vector<double> t(segments + 1, 0.0);
  for (std::size_t i = 0; i < segments; ++i)
    t[i + 1] = t[i] + std::pow((points[(i + 1) % n] - points[i]).norm(), exponentOf(p));
  return t;
}

Parameterization parseParameterization(const std::string& name) {
  if (name == "centripetal") return Parameterization::kCentripetal;
  if (name == "chord") return Parameterization::kChordLength;
  if (name == "uniform") return Parameterization::kUniform;
  throw ConfigError("parameterization " + echoed(name) + ": expected centripetal, chord or uniform");
}

const char* toString(Parameterization p) {
  switch (p) {
    case Parameterization::kCentripetal:
      return "centripetal";
    case Parameterization::kChordLength:
      return "chord";
    default:
      return "uniform";
  }
}

curves::CubicSpline3 interpolateSpline(const Points3& points, const SplineFittingConfig& config) {
  const std::size_t n = points.size();
  const bool closed = config.closed;
  if (n < (closed ? 3u : 2u))
    throw DataError("a " + std::string(closed ? "closed" : "open") + " spline needs at least " +
                    (closed ? "3" : "2") + " points, got " + std::to_string(n));
  const std::size_t segments = closed ? n : n - 1;
  std::vector<double> knots(segments + 1, 0.0), h(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const double chord = (points[(i + 1) % n] - points[i]).norm();
    if (!(chord > 0.0))
      throw DataError("targets " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                      " of the ordered curve coincide; a spline cannot pass through both");
    h[i] = std::pow(chord, exponentOf(config.parameterization));
    knots[i + 1] = knots[i] + h[i];
  }
  return interpolateWithSpans(points, std::move(knots), h, config);
}

curves::CubicSpline3 interpolateSplineAt(const Points3& points, std::vector<double> knots,
                                         const SplineFittingConfig& config) {
  const std::size_t n = points.size();
  const std::size_t segments = config.closed ? n : n - 1;
  if (n < (config.closed ? 3u : 2u))
    throw ConfigError("interpolateSplineAt: a " + std::string(config.closed ? "closed" : "open") +
                      " spline needs at least " + (config.closed ? "3" : "2") + " points, got " +
                      std::to_string(n));
  if (knots.size() != segments + 1)
    throw ConfigError("interpolateSplineAt: " + std::to_string(n) + " points need " +
                      std::to_string(segments + 1) + " knots" +
                      (config.closed ? " (the closing one last)" : "") + ", got " +
                      std::to_string(knots.size()));
  std::vector<double> h(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    h[i] = knots[i + 1] - knots[i];
    if (!(h[i] > 0.0))
      throw ConfigError("interpolateSplineAt: knot " + std::to_string(i + 1) + " does not follow knot " +
                        std::to_string(i) + "; the knots must increase");
  }
  return interpolateWithSpans(points, std::move(knots), h, config);
}

curves::CubicSpline3 fitSpline(const Points3& points, bool closed,
                               std::optional<Parameterization> parameterization, double smoothing) {
  if (!(smoothing > 0.0))
    return interpolateSpline(points, {parameterization.value_or(Parameterization::kCentripetal), closed});
  if (!parameterization) return smoothingSpline(points, smoothing, nullptr, closed);
  const std::vector<double> knots = knotParameter(points, *parameterization, closed);
  return smoothingSpline(points, smoothing, &knots, closed);
}

}  // namespace spacecurve::curves
