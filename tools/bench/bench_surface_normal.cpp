// Benchmark: normals for curve poses from a dense surface scan. spacecurve's SurfaceNormal (CGAL jet
// fitting, adaptive neighbourhood, MST orientation; kd-tree build included) against PCL's
// NormalEstimationOMP (PCA, k = 48 and k = 384, the smallest and largest neighbourhoods spacecurve tries) on
// the same query points and search surface. The surface is a sphere
// cap (R = 120, polar angle up to 50 degrees, noise sigma 0.05) of N points; the queries are Q points of
// a wavy ring on it. Medians of repeated runs; angle errors against the analytic normal.
//
//   bench_surface_normal [--sizes 100000,1000000,10000000] [--queries 10000] [--repeat 3] [--threads 2]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include "bench_args.h"
#include "spacecurve/poses/surface_normal.h"

namespace {
using Clock = std::chrono::steady_clock;

struct Errors {
  double mean = 0, max = 0;
};

Errors errors(const spacecurve::Points3& est, const spacecurve::Points3& truth) {
  Errors e;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    double a = std::atan2(est[i].cross(truth[i]).norm(), est[i].dot(truth[i])) * 180 / M_PI;
    a = std::min(a, 180 - a);
    e.mean += a / truth.size();
    e.max = std::max(e.max, a);
  }
  return e;
}
}  // namespace

int main(int argc, char** argv) {
  std::size_t queries = 10000;
  const spacecurve::bench::Args args = spacecurve::bench::parseArgs(
      argc, argv, {{100000, 1000000, 10000000}, 3, 2}, [&](const std::string& name, const std::string& value) {
        if (name == "--queries") queries = std::stoull(value);
      });
  const std::vector<std::size_t>& sizes = args.sizes;
  const int repeat = args.repeat, threads = args.threads;
  std::printf("| surface points | queries | method | median s (of %d) | mean err deg | max err deg | speed-up |\n", repeat);
  std::printf("|---:|---:|---|---:|---:|---:|---:|\n");
  const double r = 120, cos_max = std::cos(50 * M_PI / 180);
  for (const std::size_t n : sizes) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(0, 1);
    std::normal_distribution<double> noise(0, 0.05);
    spacecurve::Points3 scan(n);
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->reserve(n);
    for (auto& p : scan) {
      const double c = cos_max + (1 - cos_max) * unit(rng), a = 2 * M_PI * unit(rng), s = std::sqrt(1 - c * c);
      p = r * Eigen::Vector3d(s * std::cos(a), s * std::sin(a), c) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
    spacecurve::Points3 curve, truth;
    auto query_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (std::size_t i = 0; i < queries; ++i) {
      const double a = 2 * M_PI * i / queries, t = (30 + 5 * std::sin(3 * a)) * M_PI / 180;
      const Eigen::Vector3d u(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      curve.push_back(r * u);
      truth.push_back(u);
      query_cloud->push_back(pcl::PointXYZ(static_cast<float>(r * u.x()), static_cast<float>(r * u.y()), static_cast<float>(r * u.z())));
    }
    std::vector<double> ours, theirs, theirs_big;
    Errors ours_err, theirs_err, theirs_big_err;
    for (int rep = 0; rep < repeat; ++rep) {
      auto start = Clock::now();
      spacecurve::poses::SurfaceNormalConfig config;
      config.num_threads = threads;
      const spacecurve::poses::SurfaceNormal normals(scan, config);
      const spacecurve::Points3 est = normals.normalsAt(curve);
      ours.push_back(std::chrono::duration<double>(Clock::now() - start).count());
      ours_err = errors(est, truth);

      for (const int k : {48, 384}) {  // PCL at the smallest and the largest neighbourhood spacecurve tries
        start = Clock::now();
        pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(static_cast<unsigned>(threads));
        ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
        ne.setInputCloud(query_cloud);
        ne.setSearchSurface(cloud);
        ne.setKSearch(k);
        pcl::PointCloud<pcl::Normal> out;
        ne.compute(out);
        (k == 48 ? theirs : theirs_big).push_back(std::chrono::duration<double>(Clock::now() - start).count());
        spacecurve::Points3 pcl_est;
        for (const auto& q : out) pcl_est.emplace_back(q.normal_x, q.normal_y, q.normal_z);
        (k == 48 ? theirs_err : theirs_big_err) = errors(pcl_est, truth);
      }
    }
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    std::sort(theirs_big.begin(), theirs_big.end());
    const double a = ours[ours.size() / 2], b = theirs[theirs.size() / 2], c = theirs_big[theirs_big.size() / 2];
    std::printf("| %zu | %zu | spacecurve SurfaceNormal (CGAL jets) | %.3f | %.3f | %.3f | %.2fx |\n", n, queries, a,
                ours_err.mean, ours_err.max, b / a);
    std::printf("| %zu | %zu | PCL NormalEstimationOMP k=48 | %.3f | %.3f | %.3f | 1x |\n", n, queries, b,
                theirs_err.mean, theirs_err.max);
    std::printf("| %zu | %zu | PCL NormalEstimationOMP k=384 | %.3f | %.3f | %.3f | %.2fx |\n", n, queries, c,
                theirs_big_err.mean, theirs_big_err.max, b / c);
    std::fflush(stdout);
  }
  return 0;
}
