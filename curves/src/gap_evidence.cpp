#include "spacecurve/curves/gap_evidence.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <boost/math/special_functions/gamma.hpp>

namespace spacecurve::curves {

double GapSums::shape() const {
  if (count < 2) return 1.0;
  const double m = mean();
  const double variance = std::max(0.0, sum_squares / static_cast<double>(count) - m * m);
  if (!(variance > 0.0)) return 400.0;
  return std::clamp(m * m / variance, 0.5, 400.0);
}

double outlierGapLength(const GapSums& sums, double alpha, std::size_t among) {
  if (sums.count == 0 || !(sums.mean() > 0.0)) return 0.0;
  const double k = sums.shape();
  const double n = static_cast<double>(among > 0 ? among : sums.count);
  const double q = std::clamp(alpha / n, 1e-300, 0.5);
  return sums.mean() / k * boost::math::gamma_q_inv(k, q);
}

namespace {

// The angle between the direction in which the curve leaves through `end` and the chord to `other`.
double endAngleDeg(const Eigen::Vector3d& end, const std::optional<Eigen::Vector3d>& leaves,
                   const Eigen::Vector3d& other) {
  const Eigen::Vector3d chord = other - end;
  if (!leaves || !(chord.norm() > 0.0)) return 180.0;
  return std::acos(std::clamp(leaves->dot(chord.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

std::optional<Eigen::Vector3d> endDirection(const Eigen::Vector3d& end, const Points3& near) {
  if (near.empty()) return std::nullopt;
  Eigen::Vector3d centroid = end;
  for (const auto& p : near) centroid += p;
  centroid /= static_cast<double>(near.size() + 1);
  Eigen::Matrix3d scatter = (end - centroid) * (end - centroid).transpose();
  for (const auto& p : near) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d values = eig.eigenvalues();                            // ascending
  if (!(values(2) > 0.0) || values(1) > 0.5 * values(2)) return std::nullopt;  // a point or a blob
  const Eigen::Vector3d t = eig.eigenvectors().col(2);
  double lo = 0.0, hi = 0.0;
  for (const auto& p : near) {
    const double o = (p - end).dot(t);
    lo = std::min(lo, o);
    hi = std::max(hi, o);
  }
  const double span = std::max(-lo, hi);
  if (!(span > 0.0) || (lo < -0.25 * span && hi > 0.25 * span)) return std::nullopt;  // points on both sides
  const Eigen::Vector3d away = end - centroid;
  if (!(away.norm() > 0.0)) return std::nullopt;
  return Eigen::Vector3d(away.normalized());
}

double continuationAngleDeg(const Eigen::Vector3d& a, const std::optional<Eigen::Vector3d>& da,
                            const Eigen::Vector3d& b, const std::optional<Eigen::Vector3d>& db) {
  return std::max(endAngleDeg(a, da, b), endAngleDeg(b, db, a));
}

ClosureEvidence closureEvidence(const Eigen::Vector3d& first, const std::optional<Eigen::Vector3d>& end_first,
                                const Eigen::Vector3d& last, const std::optional<Eigen::Vector3d>& end_last,
                                const GapSums& sums, double largest_internal,
                                const GapEvidenceConfig& config) {
  ClosureEvidence e;
  e.closing_gap = (last - first).norm();
  e.largest_internal = largest_internal;
  // A closed loop has one gap more than the open path: the closing one, which is its largest by
  // construction (the spanning tree leaves out the loop's largest gap).
  e.outlier_gap = outlierGapLength(sums, config.alpha, sums.count + 1);
  e.continuation_deg = continuationAngleDeg(last, end_last, first, end_first);
  e.outlier_gap = std::max(e.outlier_gap, config.largest_ratio * largest_internal);
  // A closing segment that continues both ends smoothly lets the gap run a little past the outlier limit
  // (random spacing puts a loop's largest gap there now and then). The other way round (a small gap
  // excusing a sharper turn) would close a hairpin's parallel ends, which turn by 90 degrees.
  const double ratio = e.outlier_gap > 0.0 ? e.closing_gap / e.outlier_gap : 0.0;
  const bool smooth = e.continuation_deg <= config.smooth_continuation_deg;
  const bool small_gap = ratio <= (smooth ? config.smooth_gap_ratio : 1.0);
  const double mean_deg = 0.5 * (endAngleDeg(last, end_last, first) + endAngleDeg(first, end_first, last));
  const bool continues =
      e.continuation_deg <= config.closing_continuation_deg ||
      (e.continuation_deg <= config.lenient_continuation_deg && mean_deg <= config.lenient_mean_deg);
  const bool short_gap = e.closing_gap <= 0.2 * (sums.sum + e.closing_gap);
  e.closed = sums.count >= 2 && small_gap && continues && short_gap;
  e.weak =
      (ratio > 0.7 && ratio < 1.4) || std::abs(e.continuation_deg - config.closing_continuation_deg) < 10.0;
  const std::string relation = ratio <= 1.0 ? "is within"
                               : small_gap  ? fmt::format("is within {:.3g} times", config.smooth_gap_ratio)
                                            : std::string("exceeds");
  const std::string gaps = fmt::format(
      "the closing gap {:.4g} {} {:.4g}, the outlier limit among {} gaps of this curve (mean {:.4g}, largest "
      "{:.4g})",
      e.closing_gap, relation, e.outlier_gap, sums.count + 1, sums.mean(), largest_internal);
  if (e.closed)
    e.reason =
        fmt::format("closed: {}, and closing it turns the ends by {:.3g} deg", gaps, e.continuation_deg);
  else if (sums.count < 2)
    e.reason = "open: too few targets to close";
  else if (!small_gap)
    e.reason = "open: " + gaps;
  else if (!continues)
    e.reason = fmt::format(
        "open: a closing segment would turn the ends by {:.3g} deg (more than {:.3g}, or up to {:.3g} only "
        "where "
        "the two ends average {:.3g} or less)",
        e.continuation_deg, config.closing_continuation_deg, config.lenient_continuation_deg,
        config.lenient_mean_deg);
  else
    e.reason =
        fmt::format("open: the closing gap {:.4g} is over a fifth of the curve's length", e.closing_gap);
  return e;
}

}  // namespace spacecurve::curves
