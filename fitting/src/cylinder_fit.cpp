#include "spacecurve/fitting/cylinder_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "cylinder_hypotheses.h"
#include "cylinder_refinement.h"
#include "cylinder_scan.h"
#include "spacecurve/common/coordinate_range.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/kd_tree.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/common/random.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::fitting {
namespace {

using detail::Candidate;
using detail::Cylinder;

constexpr std::size_t kMinPoints = 6;

struct Shape {
  double diagonal = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d spread =
      Eigen::Vector3d::Zero();  ///< standard deviations along the principal axes, descending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< principal directions, matching columns
};

Shape shapeOf(const Points3& points, const std::vector<std::size_t>& sample) {
  Shape s;
  Eigen::Vector3d lo = points[sample[0]], hi = lo;
  for (const std::size_t i : sample) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
    s.centroid += points[i];
  }
  s.centroid /= static_cast<double>(sample.size());
  s.diagonal = (hi - lo).norm();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const std::size_t i : sample) {
    const Eigen::Vector3d v = points[i] - s.centroid;
    cov += v * v.transpose();
  }
  cov /= static_cast<double>(sample.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  for (int k = 0; k < 3; ++k) {
    s.spread[k] = std::sqrt(std::max(0.0, eig.eigenvalues()[2 - k]));
    s.axes.col(k) = eig.eigenvectors().col(2 - k);
  }
  return s;
}

std::vector<std::size_t> within(const std::vector<double>& e, const std::vector<std::size_t>& of, double t) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < e.size(); ++k)
    if (std::abs(e[k]) <= t) out.push_back(of[k]);
  return out;
}

// A refined cylinder with the inlier threshold it settled at (Refined's rms is not needed here).
struct Settled : detail::Refined {
  double threshold = 0.0;
};

// Alternates inlier selection and refinement on `subset` until the inlier set and threshold settle.
Settled settle(const Points3& points, const std::vector<std::size_t>& subset, const Candidate& start,
               double coarse, double fixed_threshold, double floor, const CylinderFitConfig& config) {
  Settled s;
  s.cylinder = start.cylinder;
  s.threshold = start.threshold;
  std::vector<std::size_t> previous;
  for (int round = 0; round < 10; ++round) {
    const auto e = detail::residuals(points, &subset, s.cylinder, config.num_threads);
    const auto inliers = within(e, subset, s.threshold);
    if (inliers.size() < kMinPoints) break;
    const detail::Refined r =
        detail::refineCylinder(points, inliers, s.cylinder, config.refinement_iterations, config.num_threads);
    s.cylinder = r.cylinder;
    s.iterations += r.iterations;
    s.converged = r.converged;
    double next = fixed_threshold;
    if (fixed_threshold <= 0.0) {
      std::vector<double> abs_e = detail::residuals(points, &inliers, s.cylinder, config.num_threads);
      for (double& v : abs_e) v = std::abs(v);
      next = std::clamp(kThresholdSigmas * 1.4826 * median(abs_e), floor, coarse);
    }
    const bool stable = inliers == previous && std::abs(next - s.threshold) <= 0.02 * s.threshold;
    s.threshold = next;
    if (stable) break;
    previous = inliers;
  }
  return s;
}

double msac(const std::vector<double>& e, double t) {
  double score = 0.0;
  for (const double v : e) score += std::min(v * v, t * t);
  return score;
}

std::string count(std::size_t n) { return std::to_string(n); }

// A refined candidate of the direction search: its MSAC score at the coarse threshold, its inliers at its
// own threshold and the angle about its axis they cover (36 bins of 10 degrees).
struct Contender {
  Settled settled;
  double score = 0.0;
  std::size_t inliers = 0;
  double coverage_deg = 0.0;
  bool planar = false;  // the arc's own cylinder (planarArc)
};

Contender contender(const Points3& points, const std::vector<std::size_t>& subset, const Settled& s,
                    double coarse, int num_threads) {
  Contender c;
  c.settled = s;
  const std::vector<double> e = detail::residuals(points, &subset, s.cylinder, num_threads);
  c.score = msac(e, coarse);
  const Eigen::Vector3d d = s.cylinder.axis.direction.normalized();
  const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
  std::array<bool, 36> bins{};
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (!(std::abs(e[k]) <= s.threshold)) continue;
    ++c.inliers;
    const Eigen::Vector3d r = points[subset[k]] - s.cylinder.axis.point;
    const double angle = std::atan2(r.dot(v), r.dot(u)) + M_PI;  // [0, 2 pi]
    bins[std::min<std::size_t>(35, static_cast<std::size_t>(angle / (2.0 * M_PI) * 36.0))] = true;
  }
  c.coverage_deg = 10.0 * static_cast<double>(std::count(bins.begin(), bins.end(), true));
  return c;
}

// The contender with the best MSAC score, unless the targets run round another one that explains nearly as
// many of them. A curve that goes round a cylinder (a closed loop, a helix) has a cylinder it does not go
// round: the 2-period closed wave z = A cos 2t on radius R lies on the parabolic cylinder z = A (1 - 2 y^2 /
// R^2), about a circular one of radius R^2 / (4 A) lying across the true axis; the outliers displaced
// radially from the true surface slide along that one and score for it. A curve covers a cylinder's whole
// turn only where the part is round under it, so a contender covering at least kRoundCoverageDeg is taken
// over a best one covering less than half a turn when it holds kRoundInlierShare of its inliers.
constexpr double kRoundCoverageDeg = 270.0;
constexpr double kRoundInlierShare = 0.9;

// Points on one plane up to their noise lie on many cylinders: every one whose section with the plane is
// close to their arc. All of them keep the points within the threshold; those with the axis off the plane's
// normal (two more free parameters) fit the noise a little better, by a margin that changes with rounding
// (28 % on one arc under clang, 5 % under gcc). The arc's own cylinder (planarArc), the one model that
// needs no more than the arc, is taken whenever it keeps kPlanarInlierShare of the inliers of the contender
// chosen before it (best scored, or tightest) with a threshold (its own robust noise) within
// kPlanarThresholdRatio of that one's (with a fixed distance_threshold every contender has it, and only the
// inliers count). A curve may lie on one
// plane and on a cylinder whose axis is not the plane's normal: a seam with an axial wave of about one
// period per turn is nearly the cylinder's section by a tilted plane, an ellipse. The circle in that plane
// then misses the ellipse by up to R (1 / cos(tilt) - 1) / 2, its threshold grows to the coarse one and
// keeps every point, while the true cylinder holds them at their noise (layout seed 14822: 15 degrees off
// the true axis, a threshold 5.5 times the true cylinder's, the noise estimated 6.6 times too high).
constexpr double kPlanarInlierShare = 0.95;
constexpr double kPlanarThresholdRatio = 1.5;

// MSAC charges every point outside the coarse threshold its square: a cylinder that leaves the outliers
// out (its own robust threshold tight) scores worse than a wrong one wide enough to take them in. Of the
// contenders that keep kTightInlierShare of the most inliers any keeps, one whose threshold is under
// kTightThresholdRatio of the best-scored one's explains the same points with less noise and is taken.
constexpr double kTightInlierShare = 0.9;
constexpr double kTightThresholdRatio = 0.9;

const Contender& tightest(const std::vector<Contender>& contenders, const Contender& best) {
  std::size_t most = 0;
  for (const Contender& c : contenders) most = std::max(most, c.inliers);
  const double needed = kTightInlierShare * static_cast<double>(std::max(most, best.inliers));
  const Contender* tight = &best;
  for (const Contender& c : contenders)
    if (static_cast<double>(c.inliers) >= needed &&
        c.settled.threshold < kTightThresholdRatio * best.settled.threshold &&
        (tight == &best || c.settled.threshold < tight->settled.threshold))
      tight = &c;
  return *tight;
}

const Contender& bestScored(const std::vector<Contender>& contenders) {
  const auto by_score = [](const Contender& a, const Contender& b) { return a.score < b.score; };
  const Contender& best =
      tightest(contenders, *std::min_element(contenders.begin(), contenders.end(), by_score));
  const Contender* planar = nullptr;
  for (const Contender& c : contenders)
    if (c.planar &&
        static_cast<double>(c.inliers) >= kPlanarInlierShare * static_cast<double>(best.inliers) &&
        c.settled.threshold <= kPlanarThresholdRatio * best.settled.threshold &&
        (planar == nullptr || c.score < planar->score))
      planar = &c;
  return planar != nullptr ? *planar : best;
}

const Contender& chooseContender(const std::vector<Contender>& contenders) {
  const Contender& best = bestScored(contenders);
  if (best.coverage_deg >= 180.0) return best;
  const Contender* round = nullptr;
  for (const Contender& c : contenders)
    if (c.coverage_deg >= kRoundCoverageDeg &&
        static_cast<double>(c.inliers) >= kRoundInlierShare * static_cast<double>(best.inliers) &&
        (!round || c.score < round->score))
      round = &c;
  return round ? *round : best;
}

// Whether the cloud is a dense sample of a curve (a seam), not of a surface: for most of a few hundred
// sampled points, the PCA of the points within `scale` of it (at least `normal_neighbours` of them) has a
// middle eigenvalue below 5 % of the largest. The neighbourhood is measured at the scale of the hypothesis
// threshold, not by the nearest points: on a dense noisy curve the nearest points form a blob of the noise
// (three similar eigenvalues, a PCA "normal" pointing anywhere), while a surface stays two-dimensional at
// any scale above its noise. Deterministic: each point's test depends only on its index.
bool isCurveLike(const Points3& points, double scale, const CylinderFitConfig& config) {
  constexpr std::size_t kTreePoints = 20000, kQueries = 256;
  const auto tree_indices = sampleIndices(points.size(), kTreePoints, config.seed + 4);
  Points3 tree_points;
  tree_points.reserve(tree_indices.size());
  for (const std::size_t i : tree_indices) tree_points.push_back(points[i]);
  const KdTree3 tree(tree_points);
  const auto queries = sampleIndices(points.size(), kQueries, config.seed + 5);
  std::vector<char> linear(queries.size(), 0);
  parallelFor(queries.size(), config.num_threads, [&](std::size_t k) {
    std::vector<std::size_t> near;
    tree.indicesWithin(points[queries[k]], scale, near);
    if (near.size() < static_cast<std::size_t>(config.normal_neighbours)) {
      near.clear();
      for (const auto& nb :
           tree.nearest(points[queries[k]], static_cast<std::size_t>(config.normal_neighbours)))
        near.push_back(nb.index);
    }
    if (near.size() < 3) return;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::size_t i : near) mean += tree_points[i];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const std::size_t i : near) cov += (tree_points[i] - mean) * (tree_points[i] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
    linear[k] = eig.eigenvalues()[1] < 0.05 * eig.eigenvalues()[2];
  });
  return 2 * static_cast<std::size_t>(std::count(linear.begin(), linear.end(), 1)) > queries.size();
}

// PCA normals of the sample points from their nearest neighbours within a subsample of the cloud. Returns
// none when most neighbourhoods are linear (dense samples of a curve, not of a surface).
Points3 estimateNormals(const Points3& points, const std::vector<std::size_t>& sample,
                        const CylinderFitConfig& config) {
  const auto tree_indices = sampleIndices(points.size(), config.max_normal_tree_points, config.seed + 3);
  Points3 tree_points;
  tree_points.reserve(tree_indices.size());
  for (const std::size_t i : tree_indices) tree_points.push_back(points[i]);
  const KdTree3 tree(tree_points);
  Points3 normals(sample.size(), Eigen::Vector3d::Zero());
  std::vector<char> linear(sample.size(), 0);
  parallelFor(sample.size(), config.num_threads, [&](std::size_t k) {
    const auto near = tree.nearest(points[sample[k]], static_cast<std::size_t>(config.normal_neighbours));
    if (near.size() < 3) return;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& nb : near) mean += tree_points[nb.index];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& nb : near)
      cov += (tree_points[nb.index] - mean) * (tree_points[nb.index] - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    normals[k] = eig.eigenvectors().col(0);
    linear[k] = eig.eigenvalues()[1] < 0.05 * eig.eigenvalues()[2];
  });
  if (2 * static_cast<std::size_t>(std::count(linear.begin(), linear.end(), 1)) > sample.size()) return {};
  return normals;
}

// Coarse-to-fine search over axis directions. A grid direction is up to ~0.7 spacing off the true axis,
// which smears the projected circle by up to half the extent times that angle: each stage scores with
// the threshold widened by that much (the same for every direction, so MSAC scores compare), and the
// best coarse directions are searched again on a finer grid around them.
std::vector<Candidate> searchAxisDirections(const Points3& points, const std::vector<std::size_t>& scoring,
                                            const Shape& shape, bool planar, detail::HypothesisLimits limits,
                                            const CylinderFitConfig& config, std::size_t& hypotheses) {
  const double base = limits.threshold;
  if (planar) {  // on one plane: only a circle in it, with the axis along the plane normal, holds them
    return detail::searchDirections(points, scoring, {shape.axes.col(2)}, 0.0, limits, 1, hypotheses);
  }
  const Eigen::Vector3d centre = config.axis_prior ? *config.axis_prior : Eigen::Vector3d::UnitZ();
  const double cap = config.axis_prior ? config.axis_prior_max_angle_deg * M_PI / 180.0 : M_PI / 2;
  double spacing = 0.0;
  const auto coarse = detail::directionGrid(centre, cap, config.directions, spacing);
  limits.threshold = base + 0.5 * shape.diagonal * std::sin(0.7 * spacing);
  const auto rough = detail::searchDirections(points, scoring, coarse, 3.0 * spacing, limits, 12, hypotheses);
  // The fine searches around each rough candidate run in one parallel loop.
  std::vector<detail::DirectionGroup> groups;
  for (const Candidate& c : rough) {
    double fine_spacing = 0.0;
    auto around = detail::directionGrid(c.cylinder.axis.direction, 1.5 * spacing, 200, fine_spacing);
    groups.push_back({std::move(around), base + 0.5 * shape.diagonal * std::sin(0.7 * fine_spacing)});
  }
  return detail::searchDirectionGroups(points, scoring, groups, limits, hypotheses);
}

// What every path shares: the checked input, its shape, the coarse threshold and how it is searched.
struct Setup {
  Shape shape;
  double coarse = 0.0, floor = 0.0;
  bool planar = false, use_normals = false;
  detail::HypothesisLimits limits{};
};

Setup setUp(const Points3& points, const Points3* normals, const CylinderFitConfig& config) {
  config.validate();
  const std::size_t n = points.size();
  if (n < kMinPoints)
    throw DataError("a cylinder needs at least 6 points, got " + count(n) + "; expected 6 or more points");
  if (normals && normals->size() != n) throw ConfigError("normals", "must match the points one to one");
  checkCoordinateRange(points);
  Setup s;
  s.shape = shapeOf(points, sampleIndices(n, 100000, config.seed));
  if (!(s.shape.diagonal > 0.0))
    throw DegenerateError(
        "all points are at the same place, no cylinder fits them; expected points spread over a cylinder");
  s.coarse = config.distance_threshold > 0.0 ? config.distance_threshold : 0.01 * s.shape.diagonal;
  s.floor = 1e-9 * s.shape.diagonal;
  if (s.shape.spread[1] < 0.1 * s.coarse)
    throw DegenerateError(
        "the points are collinear (spread " + std::to_string(s.shape.spread[1]) +
        " across their line), no cylinder axis can be recovered; expected points around a cylinder");
  s.planar = s.shape.spread[2] < 0.1 * s.coarse;
  s.limits = {s.coarse,
              config.radius_min,
              config.radius_max > 0.0 ? config.radius_max : s.shape.diagonal,
              config.max_iterations,
              config.confidence,
              config.seed,
              config.num_threads};
  const bool dense = normals == nullptr && n >= config.dense_points;
  // A dense curve (a lone seam) has no surface normals: its axis is searched over directions instead.
  const bool curve = dense && !s.planar && isCurveLike(points, 3.0 * s.coarse, config);
  s.use_normals = (normals != nullptr || (dense && !curve)) && !s.planar;
  return s;
}

NoModelError noRadius(const detail::HypothesisLimits& limits, std::size_t inliers, std::size_t sample) {
  return NoModelError("no cylinder found: every candidate's refined radius leaves [" +
                          std::to_string(limits.radius_min) + ", " + std::to_string(limits.radius_max) +
                          "]; best candidate has " + count(inliers) + " inliers (of the " + count(sample) +
                          "-point scoring sample)",
                      inliers);
}

// The circle of `c` refined in the plane through `centre` across `normal` (the axis kept along the normal):
// Gauss-Newton on the in-plane distances |q - m| - r of the points within `threshold`, a few rounds.
detail::Cylinder circleInPlane(const Points3& points, const std::vector<std::size_t>& subset,
                               const detail::Cylinder& c, const Eigen::Vector3d& centre,
                               const Eigen::Vector3d& normal, double threshold) {
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  const auto inPlane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d((p - centre).dot(u), (p - centre).dot(v));
  };
  Eigen::Vector2d m = inPlane(c.axis.point);
  double r = c.radius;
  for (int round = 0; round < 20; ++round) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jte = Eigen::Vector3d::Zero();
    for (const std::size_t i : subset) {
      const Eigen::Vector2d d = inPlane(points[i]) - m;
      const double len = d.norm(), e = len - r;
      if (!(len > 0.0) || std::abs(e) > threshold) continue;
      const Eigen::Vector3d j(-d.x() / len, -d.y() / len, -1.0);
      jtj += j * j.transpose();
      jte += j * e;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jte);
    if (!step.allFinite()) break;
    m += step.head<2>();
    r += step.z();
    if (step.norm() < 1e-12 * std::max(1.0, r)) break;
  }
  detail::Cylinder out;
  out.axis.direction = normal;
  out.axis.point = centre + m.x() * u + m.y() * v;
  out.radius = r;
  return out;
}

// The arc's own cylinder: the axis along the normal of the points' best plane, through the centre of the
// circle they make in it. A seam without axial wave is a circular arc on one plane up to its noise, and every
// cylinder it lies on crosses the plane in an ellipse close to the arc: the direction search and a free
// refinement land on any of them (or drift to a radius past the limits). Only for points on one plane up to
// their noise (kArcPlaneSigmas).
// An arc of under 60 degrees is shorter than its radius: where no radius_max is given, the arc's own
// circle may have up to kArcRadiusOfDiagonal times the points' extent (arcs down to about 12 degrees).
constexpr double kArcRadiusOfDiagonal = 5.0;

// A cylinder found past the points' extent (CylinderFitResult::wide_radius) must hold this share of them.
constexpr double kWideRadiusInlierFraction = 0.8;

// The points are on one plane when their spread across it is within this many noise sigmas.
constexpr double kArcPlaneSigmas = 3.0;

double arcRadiusMax(const Setup& setup, const CylinderFitConfig& config) {
  return config.radius_max > 0.0 ? config.radius_max : kArcRadiusOfDiagonal * setup.shape.diagonal;
}

std::vector<Contender> planarArc(const Points3& points, const std::vector<std::size_t>& scoring,
                                 const std::vector<std::size_t>& small, const Setup& setup,
                                 const CylinderFitConfig& config, std::size_t& hypotheses) {
  const Eigen::Vector3d normal = setup.shape.axes.col(2);
  detail::HypothesisLimits limits = setup.limits;
  limits.radius_max = arcRadiusMax(setup, config);
  const std::vector<Candidate> circles =
      detail::searchDirections(points, scoring, {normal}, 0.0, limits, 1, hypotheses);
  std::vector<Contender> out;
  for (const Candidate& c : circles) {
    Settled s;
    s.cylinder = c.cylinder;
    s.threshold = c.threshold;
    for (int round = 0; round < 3; ++round) {
      s.cylinder = circleInPlane(points, small, s.cylinder, setup.shape.centroid, normal, s.threshold);
      std::vector<double> e = detail::residuals(points, &small, s.cylinder, config.num_threads);
      std::vector<double> near;
      for (const double x : e)
        if (std::abs(x) <= s.threshold) near.push_back(std::abs(x));
      if (near.size() < kMinPoints) break;
      if (config.distance_threshold <= 0.0)
        s.threshold = std::clamp(kThresholdSigmas * 1.4826 * median(near), setup.floor, setup.coarse);
    }
    if (s.cylinder.radius < limits.radius_min || s.cylinder.radius > limits.radius_max) continue;
    // On its plane up to the noise (the circle's own robust sigma), or the curve leaves it (a closed wave,
    // an axial wave) and the free refinement fits it better.
    if (setup.shape.spread[2] > kArcPlaneSigmas * s.threshold / kThresholdSigmas) continue;
    Contender arc = contender(points, small, s, setup.coarse, config.num_threads);
    arc.planar = true;
    out.push_back(arc);
  }
  return out;
}

// Whether the points may lie on one plane up to their noise, as the best-fitting contender sees the noise
// (none within the limits: they may): only then is the arc's own cylinder searched.
bool mayBeOnOnePlane(const Setup& setup, const std::vector<Contender>& contenders) {
  double threshold = std::numeric_limits<double>::infinity();
  for (const Contender& c : contenders) threshold = std::min(threshold, c.settled.threshold);
  return setup.shape.spread[2] <= kArcPlaneSigmas * threshold / kThresholdSigmas;
}

// Without normals (sparse targets, a seam, points on one plane): a search over axis directions.
CylinderFitResult fitUnoriented(const Points3& points, const Setup& setup, const CylinderFitConfig& config) {
  const std::size_t n = points.size();
  const auto scoring = sampleIndices(n, config.max_scoring_points, config.seed + 1);
  CylinderFitResult result;
  const std::vector<Candidate> candidates = searchAxisDirections(points, scoring, setup.shape, setup.planar,
                                                                 setup.limits, config, result.hypotheses);
  if (candidates.empty())
    throw NoModelError("no cylinder found: no hypothesis has a radius in [" +
                           std::to_string(setup.limits.radius_min) + ", " +
                           std::to_string(setup.limits.radius_max) + "]; best candidate has 0 inliers",
                       0);
  // Refine every candidate on a subsample and keep the one that explains it best at the coarse threshold.
  // Candidates compete on a small subsample; the winner is settled again on the larger one.
  const auto subset = sampleIndices(n, config.max_refinement_points, config.seed + 2);
  const auto small =
      sampleIndices(n, std::min<std::size_t>(config.max_refinement_points, 5000), config.seed + 2);
  std::vector<Contender> contenders;
  for (const Candidate& c : candidates) {
    const Settled s = settle(points, small, c, setup.coarse, config.distance_threshold, setup.floor, config);
    if (s.cylinder.radius < setup.limits.radius_min || s.cylinder.radius > setup.limits.radius_max) continue;
    contenders.push_back(contender(points, small, s, setup.coarse, config.num_threads));
  }
  if (mayBeOnOnePlane(setup, contenders))
    for (Contender& arc : planarArc(points, scoring, small, setup, config, result.hypotheses))
      contenders.push_back(std::move(arc));
  if (contenders.empty()) throw noRadius(setup.limits, candidates.front().inliers, scoring.size());
  const Contender& chosen = chooseContender(contenders);
  Settled best = chosen.settled;
  result.planar_arc = chosen.planar;
  if (subset.size() > small.size() && !result.planar_arc) {  // the arc's own circle stays in its plane
    Candidate winner;
    winner.cylinder = best.cylinder;
    winner.threshold = best.threshold;
    const Settled again =
        settle(points, subset, winner, setup.coarse, config.distance_threshold, setup.floor, config);
    best.cylinder = again.cylinder;
    best.threshold = again.threshold;
    best.iterations += again.iterations;
    best.converged = again.converged;
  }
  // Final pass over every point at the settled threshold (its sums of up to millions of terms: a rejected
  // step within a relative 1e-12 of the current sum is taken for rounding, the minimum reached).
  detail::InlierSet inliers =
      detail::inliersWithin(points, best.cylinder, best.threshold, config.num_threads);
  if (inliers.indices.size() >= kMinPoints && n > subset.size() && !result.planar_arc) {
    const detail::Refined r =
        detail::refineCylinder(points, inliers.indices, best.cylinder, 10, config.num_threads, 1e-12);
    best.cylinder = r.cylinder;
    best.iterations += r.iterations;
    inliers = detail::inliersWithin(points, best.cylinder, best.threshold, config.num_threads);
  }
  result.model = detail::modelOf(points, best.cylinder, inliers, best.threshold);
  result.model.iterations = static_cast<int>(result.hypotheses) + best.iterations;
  result.model.converged = best.converged;
  result.inliers = std::move(inliers.indices);
  return result;
}

// The oriented working sample of a dense cloud or of points with normals; empty when the estimated normals
// say the cloud is a curve.
detail::OrientedSample orientedSample(const Points3& points, const Points3* normals,
                                      const CylinderFitConfig& config) {
  detail::OrientedSample s;
  s.index = sampleIndices(points.size(), config.max_sample_points, config.seed + 1);
  if (normals) {
    for (const std::size_t i : s.index) s.normals.push_back((*normals)[i]);
  } else {
    s.normals = estimateNormals(points, s.index, config);
    if (s.normals.empty()) return {};
  }
  for (auto& v : s.normals) v.normalize();
  for (const std::size_t i : s.index) s.points.push_back(points[i]);
  return s;
}

detail::ExtractionLimits extractionLimits(const Setup& setup, const CylinderFitConfig& config,
                                          std::size_t sample) {
  detail::ExtractionLimits l;
  l.hypotheses = setup.limits;
  l.patch.min_cos = std::cos(config.max_normal_angle_deg * M_PI / 180.0);
  l.patch.min_coverage_deg = config.min_coverage_deg;
  l.patch.max_normal_turn_deg = config.max_normal_turn_deg;
  l.patch.max_normal_deviation_deg = config.max_normal_deviation_deg;
  l.patch.refinement_iterations = config.refinement_iterations;
  l.fixed_threshold = config.distance_threshold;
  l.floor = setup.floor;
  l.axis_prior =
      config.axis_prior ? std::optional<Eigen::Vector3d>(config.axis_prior->normalized()) : std::nullopt;
  l.prior_min_cos = std::cos(config.axis_prior_max_angle_deg * M_PI / 180.0) - 1e-12;
  l.max_scoring_points = config.max_dense_scoring_points;
  l.min_patch_points = std::max<std::size_t>(
      kMinPoints, static_cast<std::size_t>(config.min_cylinder_fraction * static_cast<double>(sample)));
  return l;
}

// Every cylinder: the oriented extraction where there are normals, else the one of the direction search.
std::vector<CylinderFitResult> fitAll(const Points3& points, const Points3* normals, const Setup& setup,
                                      const CylinderFitConfig& config, std::size_t max_cylinders) {
  if (setup.use_normals) {
    const detail::OrientedSample sample = orientedSample(points, normals, config);
    if (!sample.points.empty()) {
      auto found =
          detail::fitScan(points, normals, sample, extractionLimits(setup, config, sample.points.size()),
                          config, max_cylinders);
      if (found.empty())
        throw NoModelError(
            "no cylinder found: no candidate's patch is cylinder-like (connected, covering " +
                std::to_string(config.min_coverage_deg) + " degrees, not a plane) with a radius in [" +
                std::to_string(setup.limits.radius_min) + ", " + std::to_string(setup.limits.radius_max) +
                "]; expected a cylinder in the points",
            0);
      return found;
    }
  }
  try {
    return {fitUnoriented(points, setup, config)};
  } catch (const NoModelError& first) {
    // Every candidate's radius past the points' extent: a short arc (under 60 degrees) of a seam that
    // leaves its plane (an axial wave, so not the planar arc's case) is shorter than its radius. Where no
    // radius_max is given, searched again up to the planar arc's limit.
    if (config.radius_max > 0.0) throw;
    Setup wide = setup;
    wide.limits.radius_max = arcRadiusMax(setup, config);
    std::optional<CylinderFitResult> result;
    try {
      result = fitUnoriented(points, wide, config);
    } catch (const NoModelError&) {
      throw NoModelError(std::string(first.what()) + "; nor up to " + std::to_string(wide.limits.radius_max) +
                             " (5 times the points' extent, for a short arc)",
                         first.bestInliers());
    }
    result->wide_radius = result->model.radius > setup.limits.radius_max;
    return {std::move(*result)};
  }
}

// The checks every reported cylinder passes: enough inliers, radius within the limits, axis near the prior.
void check(const CylinderFitResult& result, std::size_t n, const Setup& setup,
           const CylinderFitConfig& config, double fraction) {
  const CylinderModel& model = result.model;
  // Points on one plane must mostly lie on the circle: a few grid points on some circle prove nothing. A
  // radius past the points' extent must hold most of them: its cylinder is the less determined.
  if (setup.planar) fraction = std::max(0.5, fraction);
  if (result.wide_radius) fraction = std::max(kWideRadiusInlierFraction, fraction);
  const auto needed = std::max<std::size_t>(
      kMinPoints, static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(n))));
  if (model.inliers < needed) {
    if (setup.planar)
      throw DegenerateError("the points lie on one plane but on no circle (best circle holds " +
                            count(model.inliers) + " of " + count(n) +
                            " points); expected points on a circle or around a cylinder");
    throw NoModelError("no cylinder found: best candidate has " + count(model.inliers) + " inliers of " +
                           count(n) + " points (radius " + std::to_string(model.radius) +
                           "); expected at least " + count(needed) + " on one cylinder",
                       model.inliers);
  }
  detail::HypothesisLimits limits = setup.limits;
  if (result.planar_arc || result.wide_radius) limits.radius_max = arcRadiusMax(setup, config);
  if (model.radius < limits.radius_min || model.radius > limits.radius_max)
    throw NoModelError("no cylinder found: the best fit has radius " + std::to_string(model.radius) +
                           ", outside [" + std::to_string(limits.radius_min) + ", " +
                           std::to_string(limits.radius_max) + "] with " + count(model.inliers) +
                           " inliers; expected a radius within the limits",
                       model.inliers);
  if (config.axis_prior) {
    const double angle =
        std::acos(std::min(1.0, std::abs(model.axis.direction.dot(config.axis_prior->normalized()))));
    if (angle > config.axis_prior_max_angle_deg * M_PI / 180.0 + 1e-12)
      throw NoModelError("no cylinder found: the best fit's axis is " + std::to_string(angle * 180 / M_PI) +
                             " degrees from the prior, with " + count(model.inliers) +
                             " inliers; expected it within axis_prior_max_angle_deg",
                         model.inliers);
  }
}

std::size_t chosen(const Points3& points, const std::vector<CylinderFitResult>& all,
                   const CylinderChoice& choice) {
  std::size_t pick = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < all.size(); ++k) {
    double key = -static_cast<double>(all[k].inliers.size());
    if (choice.kind == CylinderChoice::kNearest) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const std::size_t i : all[k].inliers) centroid += points[i];
      key = (centroid / static_cast<double>(std::max<std::size_t>(1, all[k].inliers.size())) - choice.point)
                .norm();
    }
    if (key < best) {
      best = key;
      pick = k;
    }
  }
  return pick;
}

}  // namespace

void CylinderFitConfig::validate() const {
  // Written so that NaN fails too (every comparison with NaN is false).
  if (!(distance_threshold >= 0.0) || !std::isfinite(distance_threshold))
    throw ConfigError("distance_threshold", "must be finite and >= 0 (0 = automatic)");
  if (!(radius_min >= 0.0) || !(radius_max >= 0.0) || !std::isfinite(radius_min) ||
      !std::isfinite(radius_max))
    throw ConfigError("`radius_min` and `radius_max` must be finite and >= 0");
  if (radius_max > 0.0 && radius_max < radius_min)
    throw ConfigError("radius_max", std::to_string(radius_max) + " is below `radius_min` " +
                                        std::to_string(radius_min) +
                                        "; expected `radius_max` >= `radius_min` (or 0)");
  if (!(axis_prior_max_angle_deg > 0.0) || axis_prior_max_angle_deg > 90.0)
    throw ConfigError("axis_prior_max_angle_deg", "must be in (0, 90] degrees");
  if (axis_prior && !(axis_prior->norm() > 0.0))
    throw ConfigError("axis_prior", "direction is zero; expected a direction");
  if (directions < 1) throw ConfigError("directions", "must be >= 1");
  if (max_iterations < 1) throw ConfigError("max_iterations", "must be >= 1");
  if (!(confidence > 0.0 && confidence < 1.0)) throw ConfigError("confidence", "must be in (0, 1)");
  if (max_scoring_points < kMinPoints || max_refinement_points < kMinPoints || max_sample_points < kMinPoints)
    throw ConfigError("max_scoring_points, max_refinement_points and max_sample_points must be at least 6");
  if (!(min_inlier_fraction > 0.0 && min_inlier_fraction <= 1.0))
    throw ConfigError("min_inlier_fraction", "must be in (0, 1]");
  if (!(min_cylinder_fraction >= 0.0 && min_cylinder_fraction <= 1.0))
    throw ConfigError("min_cylinder_fraction", "must be in [0, 1]");
  if (!(min_coverage_deg >= 0.0 && min_coverage_deg <= 360.0))
    throw ConfigError("min_coverage_deg", "must be in [0, 360]");
  if (!(max_normal_turn_deg > 0.0 && max_normal_turn_deg <= 90.0) ||
      !(max_normal_deviation_deg > 0.0 && max_normal_deviation_deg <= 90.0))
    throw ConfigError("max_normal_turn_deg and max_normal_deviation_deg must be in (0, 90] degrees");
  if (normal_neighbours < 3) throw ConfigError("normal_neighbours", "must be >= 3");
  if (!(max_normal_angle_deg > 0.0 && max_normal_angle_deg <= 90.0))
    throw ConfigError("max_normal_angle_deg", "must be in (0, 90] degrees");
  if (!choice.point.allFinite()) throw ConfigError("choice.point", "must be finite");
  if (viewpoint && !viewpoint->allFinite()) throw ConfigError("viewpoint", "must be finite");
}

namespace {

CylinderFitResult fitCylinderAsGiven(const Points3& points, const Points3* normals,
                                     const CylinderFitConfig& config) {
  const Setup setup = setUp(points, normals, config);
  const std::size_t several = config.choice.kind == CylinderChoice::kBest ? 1 : 16;
  std::vector<CylinderFitResult> all = fitAll(points, normals, setup, config, several);
  CylinderFitResult result = std::move(all[several == 1 ? 0 : chosen(points, all, config.choice)]);
  // A scan's cylinder is one of several objects: its patch held min_cylinder_fraction of the sample.
  check(result, points.size(), setup, config, result.used_normals ? 1e-12 : config.min_inlier_fraction);
  return result;
}

// Extreme scales (issue 17): the fit's tolerances are tuned for extents of about 1e-6 to 1e6 and for
// points near the origin; at 1e9 the radius came out 2.5e-4 off, at 1e-9 the axis 0.23 degrees. Points
// beyond that are centred on their bounding box and scaled by a power of two (exact: it changes no
// mantissa), fitted, and the model mapped back. Points within it are fitted as given, without a copy.
struct Normalisation {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int exponent = 0;  // points * 2^-exponent
};

std::optional<Normalisation> normalisationOf(const Points3& points) {
  Eigen::Vector3d lo = points.front(), hi = lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  if (!(extent > 0.0) || !std::isfinite(extent)) return std::nullopt;  // the fit reports the degenerate case
  const int exponent = std::ilogb(extent);
  if (std::abs(exponent) <= 20 && centre.norm() <= std::ldexp(extent, 10)) return std::nullopt;
  return Normalisation{centre, exponent};
}

[[noreturn]] void rethrowScaled(const Normalisation& n) {
  const std::string note =
      " (lengths in units of 2^" + std::to_string(n.exponent) + ", the points centred and scaled to fit)";
  try {
    throw;
  } catch (const NoModelError& e) {
    throw NoModelError(e.what() + note, e.bestInliers());
  } catch (const DegenerateError& e) {
    throw DegenerateError(e.what() + note);
  }
}

}  // namespace

CylinderFitResult fitCylinder(const Points3& points, const Points3* normals,
                              const CylinderFitConfig& config) {
  config.validate();
  if (points.size() < kMinPoints) return fitCylinderAsGiven(points, normals, config);  // its error
  checkCoordinateRange(points);
  const std::optional<Normalisation> n = normalisationOf(points);
  if (!n) return fitCylinderAsGiven(points, normals, config);
  Points3 scaled(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    scaled[i] = (points[i] - n->centre) * std::ldexp(1.0, -n->exponent);
  CylinderFitConfig c = config;
  for (double* length : {&c.distance_threshold, &c.radius_min, &c.radius_max})
    *length = std::ldexp(*length, -n->exponent);
  // Points, not lengths: moved with the points.
  c.choice.point = (c.choice.point - n->centre) * std::ldexp(1.0, -n->exponent);
  if (c.viewpoint) c.viewpoint = (*c.viewpoint - n->centre) * std::ldexp(1.0, -n->exponent);
  CylinderFitResult result;
  try {
    result = fitCylinderAsGiven(scaled, normals, c);
  } catch (const NoModelError&) {
    rethrowScaled(*n);
  } catch (const DegenerateError&) {
    rethrowScaled(*n);
  }
  CylinderModel& m = result.model;
  m.axis.point =
      std::ldexp(1.0, n->exponent) * m.axis.point + n->centre;  // still the axis point nearest the inliers
  for (double* length : {&m.radius, &m.rms, &m.threshold}) *length = std::ldexp(*length, n->exponent);
  return result;
}

std::vector<CylinderFitResult> fitCylinders(const Points3& points, const Points3* normals,
                                            const CylinderFitConfig& config, std::size_t max_cylinders) {
  const Setup setup = setUp(points, normals, config);
  if (max_cylinders == 0) return {};
  std::vector<CylinderFitResult> all = fitAll(points, normals, setup, config, max_cylinders);
  if (!setup.use_normals || !all.front().used_normals) {
    check(all.front(), points.size(), setup, config, config.min_inlier_fraction);
    return all;
  }
  // A cylinder whose radius or axis left the limits in the full-resolution settling is dropped.
  std::vector<CylinderFitResult> kept;
  std::optional<NoModelError> first;
  for (auto& r : all) {
    try {
      check(r, points.size(), setup, config, 1e-12);
      kept.push_back(std::move(r));
    } catch (const NoModelError& e) {
      if (!first) first = e;
    }
  }
  if (kept.empty()) throw *first;
  return kept;
}

}  // namespace spacecurve::fitting
