// SurfaceNormal: grid neighbourhoods, closed-form quadric or CGAL jet fitting (Monge form), MST orientation;
// the only translation unit with CGAL.
#include "spacecurve/poses/surface_normal.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <tuple>
#include <utility>

#define CGAL_EIGEN3_ENABLED 1
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <Eigen/Eigenvalues>

#include "spacecurve/common/error.h"
#include "spacecurve/common/point_grid.h"
#include "spacecurve/common/parallel.h"

namespace spacecurve::poses {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Monge = CGAL::Monge_via_jet_fitting<Kernel>;

Eigen::Vector3d toEigen(const Vector& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d toEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Noise estimate of a least-squares quadric z = f(x, y) through the first `use` points, in their PCA frame
// centred on the first: sqrt(SSE / (use - 6)).
double quadricNoise(const std::vector<Point>& pts, std::size_t use) {
  const Eigen::Vector3d centre = toEigen(pts[0]);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < use; ++i) mean += toEigen(pts[i]);
  mean /= static_cast<double>(use);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < use; ++i) cov += (toEigen(pts[i]) - mean) * (toEigen(pts[i]) - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d n = eig.eigenvectors().col(0), u = eig.eigenvectors().col(2), v = eig.eigenvectors().col(1);
  const double scale = std::sqrt(std::max(eig.eigenvalues()[2], 1e-300) / static_cast<double>(use));
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Vector6 atz = Vector6::Zero();
  std::vector<Vector6> rows(use);
  std::vector<double> zs(use);
  for (std::size_t i = 0; i < use; ++i) {
    const Eigen::Vector3d d = toEigen(pts[i]) - centre;
    const double x = d.dot(u) / scale, y = d.dot(v) / scale;
    rows[i] << 1.0, x, y, x * x, x * y, y * y;
    zs[i] = d.dot(n);
    ata += rows[i] * rows[i].transpose();
    atz += rows[i] * zs[i];
  }
  const Vector6 beta = ata.ldlt().solve(atz);
  double sse = 0.0;
  for (std::size_t i = 0; i < use; ++i) sse += std::pow(zs[i] - rows[i].dot(beta), 2);
  return std::sqrt(sse / static_cast<double>(use - 6));
}

// The quadric z = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2 (a degree-2 jet) in a fixed frame: normal
// equations accumulated point by point, so nested neighbourhoods cost one pass.
struct QuadricFrame {
  Eigen::Vector3d origin, u, v, n;
  double scale;  // x, y are divided by it (conditioning of the normal equations)
};
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct QuadricSums {
  Matrix6 ata = Matrix6::Zero();
  Vector6 atz = Vector6::Zero();
  double zz = 0.0;
  std::size_t count = 0;

  void add(const QuadricFrame& f, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - f.origin;
    const double x = d.dot(f.u) / f.scale, y = d.dot(f.v) / f.scale, z = d.dot(f.n);
    Vector6 row;
    row << 1.0, x, y, x * x, x * y, y * y;
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row);
    atz += row * z;
    zz += z * z;
    ++count;
  }
  // Coefficients and the noise estimate sqrt(SSE / (count - 6)), SSE = z'z - c'A'z at the solution.
  std::pair<Vector6, double> solve() const {
    const Matrix6 full = ata.selfadjointView<Eigen::Lower>();
    const Vector6 c = full.ldlt().solve(atz);
    const double sse = std::max(0.0, zz - c.dot(atz));
    return {c, std::sqrt(sse / static_cast<double>(count - 6))};
  }
};

double quadricHeight(const Vector6& c, double x, double y) {
  return c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y;
}

}  // namespace

struct SurfaceNormal::Impl {
  Impl(const Points3& surface, const SurfaceNormalConfig& c) : config(c), grid(surface, c.num_threads) {
    if (config.max_distance <= 0.0) config.max_distance = 0.02 * (grid.upper() - grid.lower()).norm();
  }
  SurfaceNormalConfig config;
  PointGrid grid;  // holds its own copy of the scan

  SurfaceEstimate one(const Eigen::Vector3d& query) const;
  // The fit on `sheet` (nearest point first); fills everything of `out` but `nearest`.
  void fitCgal(const Eigen::Vector3d& query, const Points3& sheet, SurfaceEstimate& out) const;
  void fitQuadric(const Eigen::Vector3d& query, const Points3& sheet, const QuadricFrame& frame,
                  SurfaceEstimate& out) const;
  std::size_t needed() const { return static_cast<std::size_t>((config.jet_degree + 1) * (config.jet_degree + 2) / 2) + 2; }
  // The largest size that fits as well as the best: within `residual_factor` of the smallest noise
  // estimate, each estimate allowed its own sampling spread (relative sigma 1 / sqrt(2 (k - 6))) x 4.
  int choose(const std::vector<std::pair<int, double>>& trials, const Eigen::Vector3d& query) const;
};

int SurfaceNormal::Impl::choose(const std::vector<std::pair<int, double>>& trials, const Eigen::Vector3d& query) const {
  if (trials.empty()) throw DataError("surface normal: fewer than " + std::to_string(needed()) + " scan points near (" +
                                      std::to_string(query.x()) + ", " + std::to_string(query.y()) + ", " +
                                      std::to_string(query.z()) + ")");
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [k, noise] : trials) best = std::min(best, noise * (1.0 + 4.0 / std::sqrt(2.0 * (k - 6))));
  int chosen_k = trials.front().first;
  for (const auto& [k, noise] : trials)
    if (noise <= config.residual_factor * best + 1e-15) chosen_k = k;
  return chosen_k;
}

SurfaceEstimate SurfaceNormal::Impl::one(const Eigen::Vector3d& query) const {
  SurfaceEstimate out;
  const int largest = *std::max_element(config.neighbourhoods.begin(), config.neighbourhoods.end());
  out.nearest = grid.nearest(query, 1).front().point;
  // Centred on the nearest scan point, not on the query (a query over a hole would reach across it).
  const auto around = grid.nearest(out.nearest, static_cast<std::size_t>(largest));
  // One sheet only: drop neighbours far off the PCA plane of the closest 64 (half their radius away: the
  // other face of a thin part, gross outliers).
  const std::size_t core = std::min<std::size_t>(64, around.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < core; ++k) mean += around[k].point;
  mean /= static_cast<double>(core);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < core; ++k) cov += (around[k].point - mean) * (around[k].point - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);
  const Eigen::Vector3d plane = pca.eigenvectors().col(0);
  const double reach = 0.5 * around[core - 1].distance;
  Points3 sheet;
  sheet.reserve(around.size());
  for (const auto& n : around)
    if (std::abs((n.point - mean).dot(plane)) <= reach) sheet.push_back(n.point);
  if (config.fit == SurfaceFit::kCgalJet) {
    fitCgal(query, sheet, out);
  } else {
    const double scale = std::sqrt(std::max(pca.eigenvalues()[2], 1e-300) / static_cast<double>(core));
    fitQuadric(query, sheet, {sheet.front(), pca.eigenvectors().col(2), pca.eigenvectors().col(1), plane, scale}, out);
  }
  if (config.viewpoint && out.normal.dot(*config.viewpoint - out.nearest) < 0.0) out.normal = -out.normal;
  return out;
}

void SurfaceNormal::Impl::fitQuadric(const Eigen::Vector3d& query, const Points3& sheet, const QuadricFrame& frame,
                                     SurfaceEstimate& out) const {
  // Noise estimates of the growing neighbourhoods from one pass of the normal equations.
  std::vector<int> sizes;
  for (const int k : config.neighbourhoods) {
    const std::size_t use = std::min<std::size_t>(static_cast<std::size_t>(k), sheet.size());
    if (use >= needed() && std::find(sizes.begin(), sizes.end(), static_cast<int>(use)) == sizes.end())
      sizes.push_back(static_cast<int>(use));
  }
  std::sort(sizes.begin(), sizes.end());
  std::vector<std::pair<int, double>> trials;
  std::vector<Vector6> coefficients;
  QuadricSums sums;
  for (const int use : sizes) {
    while (sums.count < static_cast<std::size_t>(use)) sums.add(frame, sheet[sums.count]);
    const auto [c, noise] = sums.solve();
    trials.push_back({use, noise});
    coefficients.push_back(c);
  }
  const int chosen_k = choose(trials, query);
  Vector6 c = coefficients[static_cast<std::size_t>(std::find_if(trials.begin(), trials.end(), [&](const auto& t) {
                                                      return t.first == chosen_k;
                                                    }) - trials.begin())];
  double noise = 0.0;
  for (const auto& t : trials)
    if (t.first == chosen_k) noise = t.second;
  // One robust pass without the neighbours beyond 3 noise sigmas (the nearest point always kept).
  QuadricSums inliers;
  const auto residual = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - frame.origin;
    return d.dot(frame.n) - quadricHeight(c, d.dot(frame.u) / frame.scale, d.dot(frame.v) / frame.scale);
  };
  for (int i = 0; i < chosen_k; ++i)
    if (i == 0 || std::abs(residual(sheet[static_cast<std::size_t>(i)])) <= 3.0 * noise) inliers.add(frame, sheet[static_cast<std::size_t>(i)]);
  if (inliers.count >= needed() && inliers.count < static_cast<std::size_t>(chosen_k)) std::tie(c, noise) = inliers.solve();
  // The normal where the query projects onto the quadric: the gradient of z(x, y) at the query's (x, y).
  const Eigen::Vector3d d = query - frame.origin;
  const double x = d.dot(frame.u) / frame.scale, y = d.dot(frame.v) / frame.scale;
  const double gx = (c[1] + 2 * c[3] * x + c[4] * y) / frame.scale, gy = (c[2] + c[4] * x + 2 * c[5] * y) / frame.scale;
  out.normal = (frame.n - gx * frame.u - gy * frame.v).normalized();
  out.projected = frame.origin + x * frame.scale * frame.u + y * frame.scale * frame.v + quadricHeight(c, x, y) * frame.n;
  out.residual = noise;
  out.neighbours = chosen_k;
}

void SurfaceNormal::Impl::fitCgal(const Eigen::Vector3d& query, const Points3& sheet_points, SurfaceEstimate& out) const {
  std::vector<Point> sheet;
  sheet.reserve(sheet_points.size());
  for (const auto& p : sheet_points) sheet.emplace_back(p.x(), p.y(), p.z());
  // Jets over growing neighbourhoods; the first point is where the Monge form is computed.
  struct Fit {
    Eigen::Vector3d normal, origin, d1, d2;
    double k1, k2, residual;
    int k;
  };
  const auto fit = [&](const std::vector<Point>& pts, std::size_t use, std::vector<double>* residuals) {
    Monge monge;
    const Monge::Monge_form form = monge(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(use),
                                         static_cast<std::size_t>(config.jet_degree), 2);
    const Eigen::Vector3d n = toEigen(form.normal_direction()).normalized();
    const Eigen::Vector3d origin = toEigen(form.origin());
    // Residuals: distances of the neighbours to the quadric z = (k1 x^2 + k2 y^2) / 2 of the Monge frame;
    // the noise estimate divides by the degrees of freedom left (6 parameters per quadric).
    const Eigen::Vector3d d1 = toEigen(form.maximal_principal_direction()), d2 = toEigen(form.minimal_principal_direction());
    const double k1 = form.principal_curvatures(0), k2 = form.principal_curvatures(1);
    double sse = 0.0;
    for (std::size_t i = 0; i < use; ++i) {
      const Eigen::Vector3d v = toEigen(pts[i]) - origin;
      const double x = v.dot(d1), y = v.dot(d2), z = v.dot(n);
      const double e = z - 0.5 * (k1 * x * x + k2 * y * y);
      sse += e * e;
      if (residuals) residuals->push_back(std::abs(e));
    }
    return Fit{n, origin, d1, d2, k1, k2, std::sqrt(sse / static_cast<double>(use - 6)), static_cast<int>(use)};
  };
  // Choosing k by a cheap quadric least-squares fit of each size (CGAL's jet is then fitted once).
  std::vector<std::pair<int, double>> trials;  // size, noise estimate
  for (const int k : config.neighbourhoods) {
    const std::size_t use = std::min<std::size_t>(static_cast<std::size_t>(k), sheet.size());
    if (use < needed() || (!trials.empty() && trials.back().first == static_cast<int>(use))) continue;
    trials.push_back({static_cast<int>(use), quadricNoise(sheet, use)});
  }
  const int chosen_k = choose(trials, query);
  // CGAL's jet at that size, then one robust pass without the neighbours beyond 3 noise sigmas.
  std::vector<double> residuals;
  Fit final_fit = fit(sheet, static_cast<std::size_t>(chosen_k), &residuals);
  std::vector<Point> inliers{sheet.front()};
  for (std::size_t i = 1; i < residuals.size(); ++i)
    if (residuals[i] <= 3.0 * final_fit.residual) inliers.push_back(sheet[i]);
  if (inliers.size() >= needed() && inliers.size() < residuals.size()) final_fit = fit(inliers, inliers.size(), nullptr);
  // The normal where the query projects onto the quadric, not at the fit's origin (the nearest scan point
  // can be a spacing away): the gradient of z = (k1 x^2 + k2 y^2) / 2 at the query's (x, y).
  const Eigen::Vector3d v = query - final_fit.origin;
  const double x = v.dot(final_fit.d1), y = v.dot(final_fit.d2);
  out.normal = (final_fit.normal - final_fit.k1 * x * final_fit.d1 - final_fit.k2 * y * final_fit.d2).normalized();
  out.residual = final_fit.residual;
  out.neighbours = final_fit.k;
  out.projected = final_fit.origin + x * final_fit.d1 + y * final_fit.d2 +
                  0.5 * (final_fit.k1 * x * x + final_fit.k2 * y * y) * final_fit.normal;
}

SurfaceNormal::SurfaceNormal(const Points3& surface, const SurfaceNormalConfig& config) {
  if (surface.size() < 24) throw DataError("a surface scan needs at least 24 points, got " + std::to_string(surface.size()));
  if (config.neighbourhoods.empty() ||
      *std::min_element(config.neighbourhoods.begin(), config.neighbourhoods.end()) < 10)
    throw ConfigError("surface normal: neighbourhood sizes must be at least 10 points");
  if (config.jet_degree != 2) throw ConfigError("surface normal: only degree-2 jets are supported");
  if (!(config.residual_factor >= 1.0)) throw ConfigError("surface normal: residual factor must be >= 1");
  impl_ = std::make_unique<Impl>(surface, config);
}

SurfaceNormal::~SurfaceNormal() = default;

Eigen::Vector3d SurfaceNormal::normalAt(const Eigen::Vector3d& p) const { return impl_->one(p).normal; }

std::vector<SurfaceEstimate> SurfaceNormal::estimate(const Points3& positions) const {
  std::vector<SurfaceEstimate> out(positions.size());
  parallelFor(positions.size(), impl_->config.num_threads, [&](std::size_t j) { out[j] = impl_->one(positions[j]); });
  std::size_t worst = 0;
  for (std::size_t j = 0; j < out.size(); ++j)
    if ((out[j].nearest - positions[j]).norm() > (out[worst].nearest - positions[worst]).norm()) worst = j;
  if (!out.empty() && (out[worst].nearest - positions[worst]).norm() > impl_->config.max_distance) {
    const Eigen::Vector3d& p = positions[worst];
    throw DataError("pose " + std::to_string(worst) + " at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                    ", " + std::to_string(p.z()) + ") is " + std::to_string((out[worst].nearest - p).norm()) +
                    " from the surface scan; expected at most " + std::to_string(impl_->config.max_distance) +
                    " (is it the scan of this workpiece? --max-surface-distance)");
  }
  if (impl_->config.viewpoint || out.size() < 2) return out;
  // No viewpoint: CGAL's minimum-spanning-tree orientation over the curve's surface points (it reorders
  // the range, so each entry carries its index).
  using Tagged = std::tuple<Point, Vector, std::size_t>;
  std::vector<Tagged> tagged;
  tagged.reserve(out.size());
  for (std::size_t j = 0; j < out.size(); ++j) {  // on the query positions: distinct along the curve,
    const auto& e = out[j];                          // unlike nearest scan points, which dense poses share
    tagged.emplace_back(Point(positions[j].x(), positions[j].y(), positions[j].z()),
                        Vector(e.normal.x(), e.normal.y(), e.normal.z()), j);
  }
  const int k = std::min<int>(impl_->config.orientation_neighbours, static_cast<int>(out.size()) - 1);
  const auto unoriented = CGAL::mst_orient_normals(tagged, static_cast<unsigned int>(std::max(k, 2)),
                                                   CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Tagged>())
                                                       .normal_map(CGAL::Nth_of_tuple_property_map<1, Tagged>()));
  if (unoriented != tagged.end())
    throw DataError("surface normal: the curve's points fall apart into pieces that CGAL's MST orientation cannot "
                    "connect (" + std::to_string(tagged.end() - unoriented) + " of " + std::to_string(tagged.size()) +
                    " left unoriented); give --viewpoint");
  for (const auto& [point, normal, j] : tagged) out[j].normal = toEigen(normal).normalized();
  return out;
}

Points3 SurfaceNormal::normalsAt(const Points3& positions) const {
  Points3 normals;
  for (const auto& e : estimate(positions)) normals.push_back(e.normal);
  return normals;
}

}  // namespace spacecurve::poses
