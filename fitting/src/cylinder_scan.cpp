#include "cylinder_scan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "spacecurve/common/parallel.h"
#include "spacecurve/common/point_grid.h"
#include "spacecurve/common/random.h"
#include "spacecurve/common/statistics.h"

namespace spacecurve::fitting::detail {
namespace {

// Where a cylinder's patch lies along its axis: its axial range widened by the cluster epsilon, all the way
// round (SideTest says which of those points are its side).
struct Region {
  Eigen::Vector3d d, origin;
  double lo = 0.0, hi = 0.0;
  double end = 0.0;  ///< how far from either end a point may be a lid's, a bottom's, a rim's or the table's
  double height(const Eigen::Vector3d& p) const { return (p - origin).dot(d); }
  bool contains(double h) const { return h >= lo && h <= hi; }
  bool nearEnd(double h) const { return h <= lo + end || h >= hi - end; }
};

Region regionOf(const OrientedSample& s, const Extracted& e, const Cylinder& c) {
  Region r;
  r.d = c.axis.direction.normalized();
  r.origin = c.axis.point;
  r.lo = std::numeric_limits<double>::infinity();
  r.hi = -r.lo;
  for (const std::size_t i : e.patch.members) {
    const double h = (s.points[i] - r.origin).dot(r.d);
    r.lo = std::min(r.lo, h);
    r.hi = std::max(r.hi, h);
  }
  r.lo -= e.epsilon;
  r.hi += e.epsilon;
  r.end = 3.0 * e.epsilon;
  return r;
}

// Which points of a cylinder's region are its side. A full-resolution point's normal is its own where
// normals are given, else that of its nearest sample point; it must be more than 60 degrees from the axis (a
// can's lid, a cup's bottom, a rim, the table at a can's foot lie within the threshold of the side near its
// edge; least squares on them settles the radius millimetres off, 6 mm on learn38's mugs).
constexpr double kMaxAxialCos = 0.5;
// Seen from a viewpoint outside the cylinder, the side is the part facing it: a cup's inside, seen through
// its opening, faces the viewpoint from within, a wall's thickness inside the outer wall (8 mm on the mOSD
// mugs and pot, 6 mm on the tutorial mug), and one fit of both settles between them. Unless under this share
// of the points near the extracted cylinder faces the viewpoint: then the scan sees only its concave side
// (a trough, a pipe's inside) and that is the surface.
constexpr double kMinFacingShare = 0.05;

// A full-resolution point takes the normal of its nearest sample point (common/point_grid.h), looked up
// once, when the point first comes within a cylinder's threshold (a 10^6-point scan is tested again for every
// refinement).
class SideTest {
 public:
  SideTest(const OrientedSample& sample, const Points3* normals, std::size_t points,
           std::optional<Eigen::Vector3d> viewpoint, int threads)
      : sample_(sample),
        normals_(normals),
        viewpoint_(std::move(viewpoint)),
        near_(normals ? 0 : points, -1) {
    if (!normals && !sample.points.empty()) grid_.emplace(sample.points, threads);
  }

  bool side(std::size_t i, const Eigen::Vector3d& p, const Eigen::Vector3d& axis) const {
    if (normals_) {
      const Eigen::Vector3d& n = (*normals_)[i];
      return std::abs(n.dot(axis)) < kMaxAxialCos * n.norm();
    }
    if (!grid_) return true;
    if (near_[i] < 0) {
      thread_local std::vector<PointGrid::Hit> hits;
      grid_->nearestHits(p, 1, hits);
      near_[i] = static_cast<std::int32_t>(hits.front().index);
    }
    return std::abs(sample_.normals[static_cast<std::size_t>(near_[i])].dot(axis)) < kMaxAxialCos;
  }

  /// Whether only the points of `c` facing the viewpoint are its side: the viewpoint outside `c`, and at
  /// least kMinFacingShare of `inliers` (of `points`) facing it.
  bool facingOnly(const Cylinder& c, const Points3& points, const std::vector<std::size_t>& inliers) const {
    if (!viewpoint_ || inliers.empty()) return false;
    const Eigen::Vector3d d = c.axis.direction.normalized(), v = *viewpoint_ - c.axis.point;
    if ((v - v.dot(d) * d).norm() <= c.radius) return false;
    std::size_t facing = 0;
    for (const std::size_t i : inliers) facing += faces(c, points[i]);
    return static_cast<double>(facing) >= kMinFacingShare * static_cast<double>(inliers.size());
  }

  bool faces(const Cylinder& c, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = c.axis.direction.normalized(), v = p - c.axis.point;
    return (*viewpoint_ - p).dot(v - v.dot(d) * d) >= 0.0;
  }

 private:
  const OrientedSample& sample_;
  std::optional<PointGrid> grid_;  ///< of the sample's points, without given normals
  const Points3* normals_;         ///< given, one per input point
  std::optional<Eigen::Vector3d> viewpoint_;
  /// Per input point: the sample point whose normal it takes, or -1 until needed. Threads write disjoint
  /// entries.
  mutable std::vector<std::int32_t> near_;
};

// The inliers of within(): all of them, and those within its `core` distance of the surface.
struct SideInliers {
  InlierSet in;
  std::vector<std::size_t> core;
  SideInliers& operator+=(const SideInliers& o) {
    in += o.in;
    core.insert(core.end(), o.core.begin(), o.core.end());
    return *this;
  }
};

// The points of `subset` (or of all) within `t` of `c`, in `region`, not claimed, on its side; those within
// `core` (> 0) of it also in `core`.
SideInliers within(const Points3& points, const std::vector<std::size_t>* subset, const Cylinder& c, double t,
                   const Region& region, const std::vector<char>& claimed, const SideTest& side,
                   bool facing_only, double core, int threads) {
  const std::size_t n = subset ? subset->size() : points.size();
  const Eigen::Vector3d d = c.axis.direction.normalized();
  return blockedReduce<SideInliers>(n, threads, [&](std::size_t begin, std::size_t end, SideInliers& out) {
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t i = subset ? (*subset)[k] : k;
      if (claimed[i]) continue;
      const Eigen::Vector3d v = points[i] - c.axis.point;
      const double e = (v - v.dot(d) * d).norm() - c.radius;
      if (std::abs(e) > t) continue;
      const double h = region.height(points[i]);
      if (!region.contains(h)) continue;
      if (facing_only && !side.faces(c, points[i])) continue;
      if (region.nearEnd(h) && !side.side(i, points[i], d)) continue;
      out.in.indices.push_back(i);
      out.in.sse += e * e;
      if (std::abs(e) <= core) out.core.push_back(i);
    }
  });
}

// The least squares is on the inliers within 2.5 robust sigmas (1.4826 times the median absolute residual of
// the previous inliers) of the surface: the threshold of five sigmas still takes in the edge of a second
// surface near the first (a rim, a handle's root), which pulls a fit of all of them (the tutorial mug: about
// 0.0423 m untrimmed, 0.0414 m trimmed, its camera-facing wall 41-42 mm from the axis).
constexpr double kTrimSigmas = 2.5;

double trimDistance(const Points3& points, const std::vector<std::size_t>& inliers, const Cylinder& c,
                    int threads) {
  std::vector<double> e = residuals(points, &inliers, c, threads);
  for (double& v : e) v = std::abs(v);
  return kTrimSigmas * 1.4826 * median(e);
}

// The extracted cylinder settled on a subsample of the region's side points until its inliers repeat, then
// on all of them, trimmed.
CylinderFitResult settleOnPoints(const Points3& points, const OrientedSample& s, const Extracted& e,
                                 const CylinderFitConfig& config, const SideTest& side,
                                 std::vector<char>& claimed) {
  const double t = e.patch.threshold;
  const int threads = config.num_threads;
  const auto subset = sampleIndices(points.size(), config.max_refinement_points, config.seed + 2);
  Cylinder c = e.cylinder;
  const bool facing =
      config.viewpoint &&
      side.facingOnly(
          c, points,
          within(points, &subset, c, t, regionOf(s, e, c), claimed, side, false, 0.0, threads).in.indices);
  int iterations = e.iterations;
  bool converged = false;
  std::vector<std::size_t> previous;
  for (int round = 0; round < 10; ++round) {
    const double core = previous.size() >= 6 ? trimDistance(points, previous, c, threads) : t;
    const SideInliers near =
        within(points, &subset, c, t, regionOf(s, e, c), claimed, side, facing, core, threads);
    if (near.in.indices.size() < 6 || near.in.indices == previous || near.core.size() < 6) break;
    const Refined r = refineCylinder(points, near.core, c, config.refinement_iterations, threads);
    c = r.cylinder;
    iterations += r.iterations;
    converged = r.converged;
    previous = near.in.indices;
  }
  const double core = previous.size() >= 6 ? trimDistance(points, previous, c, threads) : 0.0;
  SideInliers all = within(points, nullptr, c, t, regionOf(s, e, c), claimed, side, facing, core, threads);
  if (all.core.size() >= 6) {
    const Refined r = refineCylinder(points, all.core, c, 10, threads, 1e-12);
    c = r.cylinder;
    iterations += r.iterations;
    all = within(points, nullptr, c, t, regionOf(s, e, c), claimed, side, facing, 0.0, threads);
  }
  InlierSet& in = all.in;
  CylinderFitResult result;
  result.model = modelOf(points, c, in, t);
  result.model.iterations = iterations;
  result.model.converged = converged;
  result.used_normals = true;
  result.patch_points = e.patch.members.size();
  result.coverage_deg = e.patch.coverage_deg;
  result.credit = e.patch.credit;
  result.normal_deviation_deg = e.patch.normal_deviation_deg;
  for (const std::size_t i : in.indices) claimed[i] = 1;
  result.inliers = std::move(in.indices);
  return result;
}

}  // namespace

Eigen::Vector3d canonicalDirection(Eigen::Vector3d d) {
  d.normalize();
  const int k = std::abs(d.z()) > 1e-12 ? 2 : (std::abs(d.y()) > 1e-12 ? 1 : 0);
  return d[k] < 0 ? Eigen::Vector3d(-d) : d;
}

CylinderModel modelOf(const Points3& points, const Cylinder& c, const InlierSet& inliers, double threshold) {
  CylinderModel model;
  model.radius = c.radius;
  model.threshold = threshold;
  model.axis.direction = canonicalDirection(c.axis.direction);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const std::size_t i : inliers.indices) centroid += points[i];
  if (!inliers.indices.empty()) centroid /= static_cast<double>(inliers.indices.size());
  model.axis.point = pointNearest(c.axis, centroid);
  model.inliers = inliers.indices.size();
  model.rms =
      inliers.indices.empty() ? 0.0 : std::sqrt(inliers.sse / static_cast<double>(inliers.indices.size()));
  return model;
}

std::vector<CylinderFitResult> fitScan(const Points3& points, const Points3* normals,
                                       const OrientedSample& sample, const ExtractionLimits& limits,
                                       const CylinderFitConfig& config, std::size_t max_cylinders) {
  std::size_t hypotheses = 0;
  const std::vector<Extracted> found = extractCylinders(sample, limits, max_cylinders, hypotheses);
  std::vector<char> claimed(points.size(), 0);
  std::vector<CylinderFitResult> out;
  const SideTest side(sample, normals, points.size(), config.viewpoint, config.num_threads);
  for (const Extracted& e : found) {
    out.push_back(settleOnPoints(points, sample, e, config, side, claimed));
    out.back().hypotheses = hypotheses;
    out.back().model.iterations += static_cast<int>(hypotheses);
  }
  return out;
}

}  // namespace spacecurve::fitting::detail
