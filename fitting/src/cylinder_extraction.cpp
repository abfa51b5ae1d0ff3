#include "cylinder_extraction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "spacecurve/common/kd_tree.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/common/random.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::fitting::detail {
namespace {

// The cylinder through two oriented points: axis n1 x n2, centre where the projected normal lines meet.
bool cylinderFromPair(const Eigen::Vector3d& p1, Eigen::Vector3d n1, const Eigen::Vector3d& p2,
                      Eigen::Vector3d n2, Cylinder& c) {
  n1.normalize();
  n2.normalize();
  Eigen::Vector3d d = n1.cross(n2);
  if (!(d.norm() > std::sin(2.0 * M_PI / 180.0))) return false;
  d.normalize();
  const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
  const Eigen::Vector2d q1(p1.dot(e1), p1.dot(e2)), q2(p2.dot(e1), p2.dot(e2));
  const Eigen::Vector2d m1 = Eigen::Vector2d(n1.dot(e1), n1.dot(e2)).normalized();
  const Eigen::Vector2d m2 = Eigen::Vector2d(n2.dot(e1), n2.dot(e2)).normalized();
  Eigen::Matrix2d lines;
  lines << m1, -m2;
  if (std::abs(lines.determinant()) < 1e-6) return false;
  const Eigen::Vector2d ts = lines.inverse() * (q2 - q1);
  const Eigen::Vector2d centre = q1 + ts[0] * m1;
  c.axis = {centre.x() * e1 + centre.y() * e2, d};
  c.radius = 0.5 * ((q1 - centre).norm() + (q2 - centre).norm());
  return std::isfinite(c.radius);
}

// MSAC cost over the scoring points (sum of min(e^2, t^2) / t^2, a point whose normal disagrees costs t^2).
Candidate scorePair(const OrientedSample& s, const std::vector<std::size_t>& scoring, const Cylinder& c,
                    double t, double min_cos) {
  Candidate out;
  out.cylinder = c;
  out.threshold = t;
  const double t2 = t * t;
  const Eigen::Vector3d d = c.axis.direction;
  for (const std::size_t i : scoring) {
    const Eigen::Vector3d v = s.points[i] - c.axis.point;
    const Eigen::Vector3d w = v - v.dot(d) * d;
    const double rho = w.norm(), e = rho - c.radius;
    if (e * e <= t2 && rho > 0.0 && std::abs(w.dot(s.normals[i])) >= min_cos * rho) {
      ++out.inliers;
      out.score += e * e / t2;
    } else {
      out.score += 1.0;
    }
  }
  return out;
}

int neededPairs(double inlier_ratio, double confidence, int cap) {
  const double all_in = inlier_ratio * inlier_ratio;
  if (all_in >= 1.0 - 1e-12) return 1;
  if (all_in < 1e-15) return cap;
  return static_cast<int>(
      std::clamp(std::ceil(std::log1p(-confidence) / std::log1p(-all_in)), 1.0, static_cast<double>(cap)));
}

// Pairs drawn serially (one random stream; the second point is a random one of the first's 16, 64 or 256
// nearest sample points), made and scored in parallel in batches; the best `keep` distinct, best first.
std::vector<Candidate> localHypotheses(const OrientedSample& s, const KdTree3& tree,
                                       const std::vector<char>& alive,
                                       const std::vector<std::size_t>& scoring,
                                       const ExtractionLimits& limits, std::uint64_t seed,
                                       std::size_t& hypotheses) {
  const HypothesisLimits& h = limits.hypotheses;
  std::vector<std::size_t> live;
  for (std::size_t i = 0; i < alive.size(); ++i)
    if (alive[i]) live.push_back(i);
  SplitMix64 rng(seed);
  std::vector<Candidate> found;
  double best = std::numeric_limits<double>::infinity();
  int needed = h.max_iterations, drawn = 0;
  constexpr int kBatch = 64;
  constexpr std::size_t kNeighbours[3] = {16, 64, 256};
  while (drawn < needed) {
    const int batch = std::min(kBatch, needed - drawn);
    std::vector<std::pair<std::size_t, std::uint64_t>> draws(static_cast<std::size_t>(batch));
    for (auto& d : draws) d = {live[rng.below(live.size())], rng.next()};
    std::vector<Candidate> scored(draws.size());
    parallelFor(draws.size(), h.num_threads, [&](std::size_t k) {
      scored[k].score = std::numeric_limits<double>::infinity();
      const std::size_t a = draws[k].first;
      const auto near = tree.nearest(s.points[a], kNeighbours[(static_cast<std::size_t>(drawn) + k) % 3]);
      const std::size_t b = near[draws[k].second % near.size()].index;
      Cylinder c;
      if (a == b || !alive[b] || !cylinderFromPair(s.points[a], s.normals[a], s.points[b], s.normals[b], c))
        return;
      if (c.radius < h.radius_min || c.radius > h.radius_max) return;
      if (limits.axis_prior && std::abs(c.axis.direction.dot(*limits.axis_prior)) < limits.prior_min_cos)
        return;
      scored[k] = scorePair(s, scoring, c, h.threshold, limits.patch.min_cos);
    });
    drawn += batch;
    hypotheses += static_cast<std::size_t>(batch);
    for (const Candidate& c : scored) {
      if (!std::isfinite(c.score)) continue;
      if (c.score < best) {
        best = c.score;
        needed =
            std::max(drawn, neededPairs(static_cast<double>(c.inliers) / static_cast<double>(scoring.size()),
                                        h.confidence, h.max_iterations));
      }
      found.push_back(c);
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  std::vector<Candidate> out;
  for (const Candidate& c : found) {
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const Candidate& o) { return sameCylinder(o.cylinder, c.cylinder); });
    if (!seen) out.push_back(c);
    if (out.size() >= limits.candidates) break;
  }
  return out;
}

double sampleSpacing(const OrientedSample& s, const KdTree3& tree) {
  std::vector<double> d;
  const auto probe = sampleIndices(s.points.size(), 256, 12345);
  for (const std::size_t i : probe) {
    const auto near = tree.nearest(s.points[i], 5);
    if (near.size() == 5) d.push_back(near.back().distance);
  }
  return median(d);
}

// After a cylinder is taken, the rest of its surface goes with it: every sample point within twice its
// threshold and within its patch's axial range (widened by epsilon), whatever its normal or connection (an
// inside wall seen through an opening, a strip cut off by a handle would come back as cylinders of their
// own).
void takeRemnants(const OrientedSample& s, const Extracted& e, double epsilon, std::vector<char>& alive) {
  const Eigen::Vector3d d = e.cylinder.axis.direction.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::size_t i : e.patch.members) {
    const double h = (s.points[i] - e.cylinder.axis.point).dot(d);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!alive[i]) continue;
    const Eigen::Vector3d v = s.points[i] - e.cylinder.axis.point;
    const double h = v.dot(d);
    if (h < lo - epsilon || h > hi + epsilon) continue;
    if (std::abs((v - h * d).norm() - e.cylinder.radius) <= 2.0 * e.patch.threshold) alive[i] = 0;
  }
}

// Where `e`'s patch lies along `axis`: the smallest and largest axial position of its members.
std::pair<double, double> axialExtent(const OrientedSample& s, const Extracted& e, const Axis& axis) {
  const Eigen::Vector3d d = axis.direction.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::size_t i : e.patch.members) {
    const double h = (s.points[i] - axis.point).dot(d);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return {lo, hi};
}

// A cylinder already extracted that `e` repeats: one within sameCylinder's tolerances whose radius is within
// the larger inlier threshold of `e`'s or whose patch shares at least a quarter of the shorter one's length
// along the axis. Coaxial cylinders whose radii differ by more than the noise, stacked one on the other (a
// pot standing on a tin), are two; two stretches of one can (a band of its label lost) are one.
bool repeats(const OrientedSample& s, const Extracted& e, const std::vector<Extracted>& out) {
  return std::any_of(out.begin(), out.end(), [&](const Extracted& o) {
    if (!sameCylinder(o.cylinder, e.cylinder)) return false;
    if (std::abs(o.cylinder.radius - e.cylinder.radius) <= std::max(o.patch.threshold, e.patch.threshold))
      return true;
    const auto [lo_o, hi_o] = axialExtent(s, o, o.cylinder.axis);
    const auto [lo_e, hi_e] = axialExtent(s, e, o.cylinder.axis);
    const double shared = std::min(hi_o, hi_e) - std::max(lo_o, lo_e);
    return shared >= 0.25 * std::min(hi_o - lo_o, hi_e - lo_e);
  });
}

}  // namespace

bool sameCylinder(const Cylinder& a, const Cylinder& b) {
  const Eigen::Vector3d da = a.axis.direction.normalized(), db = b.axis.direction.normalized();
  if (std::abs(da.dot(db)) < std::cos(10.0 * M_PI / 180.0)) return false;
  const double r = std::min(a.radius, b.radius);
  if (std::abs(a.radius - b.radius) > 0.25 * std::max(a.radius, b.radius)) return false;
  const auto off = [](const Axis& axis, const Eigen::Vector3d& p) {
    const Eigen::Vector3d v = p - axis.point;
    return (v - v.dot(axis.direction.normalized()) * axis.direction.normalized()).norm();
  };
  return off(a.axis, b.axis.point) <= 0.5 * r && off(b.axis, a.axis.point) <= 0.5 * r;
}

std::vector<Extracted> extractCylinders(const OrientedSample& s, const ExtractionLimits& given,
                                        std::size_t max_cylinders, std::size_t& hypotheses) {
  std::vector<Extracted> out;
  if (s.points.size() < 10) return out;
  const KdTree3 tree(s.points);
  ExtractionLimits limits = given;
  if (!(limits.patch.cluster_epsilon > 0.0)) limits.patch.cluster_epsilon = 3.0 * sampleSpacing(s, tree);
  std::vector<char> alive(s.points.size(), 1);
  // A round whose every candidate is rejected takes their patches out (they are not cylinders: a lid, a
  // bowl, a handle) so that the next round draws among the rest; the fourth such round ends the extraction.
  int failures = 0;
  for (std::size_t round = 0; out.size() < max_cylinders && failures < 4; ++round) {
    std::vector<std::size_t> live;
    for (std::size_t i = 0; i < alive.size(); ++i)
      if (alive[i]) live.push_back(i);
    if (live.size() < limits.min_patch_points) break;
    std::vector<std::size_t> scoring;
    for (const std::size_t k :
         sampleIndices(live.size(), limits.max_scoring_points, limits.hypotheses.seed + 11 * round))
      scoring.push_back(live[k]);
    const auto candidates =
        localHypotheses(s, tree, alive, scoring, limits, limits.hypotheses.seed + 7919 * round, hypotheses);
    std::vector<Extracted> settled(candidates.size());
    parallelFor(candidates.size(), limits.hypotheses.num_threads, [&](std::size_t k) {
      settled[k].cylinder = candidates[k].cylinder;
      settled[k].patch =
          settlePatch(s, alive, settled[k].cylinder, limits.hypotheses.threshold, limits.fixed_threshold,
                      limits.floor, limits.patch, settled[k].iterations);
    });
    const Extracted* best = nullptr;
    for (const Extracted& e : settled) {
      const Cylinder& c = e.cylinder;
      if (!e.patch.cylinder_like || e.patch.members.size() < limits.min_patch_points) continue;
      if (c.radius < limits.hypotheses.radius_min || c.radius > limits.hypotheses.radius_max) continue;
      if (limits.axis_prior &&
          std::abs(c.axis.direction.normalized().dot(*limits.axis_prior)) < limits.prior_min_cos)
        continue;
      if (repeats(s, e, out)) continue;
      if (best == nullptr || e.patch.credit > best->patch.credit) best = &e;
    }
    if (best == nullptr) {
      ++failures;
      for (const Extracted& e : settled)
        for (const std::size_t i : e.patch.members) alive[i] = 0;
      continue;
    }
    for (const std::size_t i : best->patch.members) alive[i] = 0;
    takeRemnants(s, *best, limits.patch.cluster_epsilon, alive);
    out.push_back(*best);
    out.back().epsilon = limits.patch.cluster_epsilon;
  }
  return out;
}

}  // namespace spacecurve::fitting::detail
