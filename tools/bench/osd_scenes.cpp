#include "osd_scenes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include <pcl/features/normal_3d.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace spacecurve::bench {
namespace {

// Decided by hand from the scenes' colour images (the merged labels are 2, 3, ... in label order):
// cookie tins (upright or on their side), the yellow pot and its lid-down twin, mugs, cups, the Pringles
// can and the dark tin are cylinders; bowls are not (a spherical cap: no straight generatrix).
const std::map<std::string, std::set<int>> kCylinders = {
    {"learn33", {2, 3, 5, 6}},  // 2 cookie tin, 3 yellow pot (lid down), 4 bowl, 5 mug, 6 cup
    {"learn34", {2, 3}},        // 2 tin on its side, 3 yellow pot, 4 bowl
    {"learn35", {2, 3}},        // 2 yellow pot, 3 cookie tin, 4 bowl
    {"learn36", {2, 4}},        // 2 cookie tin, 3 bowl, 4 yellow pot
    {"learn37", {2, 4}},        // 2 tin on its side, 3 bowl (upside down), 4 yellow pot
    {"learn38", {2, 3, 4, 5}},  // 2 mug, 3 mug, 4 tin on its side, 5 yellow pot
    {"learn39", {2, 3, 4, 5}},  // 2 cookie tin, 3 mug, 4 mug, 5 yellow pot
    {"learn40", {2, 3, 4}},     // 2 cookie tin, 3 mug, 4 yellow pot
    {"learn41", {2, 3}},        // 2 cookie tin, 3 yellow pot on it
    {"learn42", {2, 3}},        // 2 cookie tin, 3 printed tin on it
    {"learn43", {2, 3, 4}},     // 2 Pringles can lying, 3 cookie tin, 4 dark tin
    {"learn44", {2, 3, 4}},     // 2 cookie tin, 3 Pringles can standing, 4 mug
};

Eigen::Vector3d centroidOf(const Points3& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : p) c += x;
  return c / static_cast<double>(std::max<std::size_t>(p.size(), 1));
}

Eigen::Vector3d planeNormal(const Points3& p) {
  const Eigen::Vector3d c = centroidOf(p);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : p) cov += (x - c) * (x - c).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
}

struct Fit {
  Axis axis;
  double radius = 0.0;
};

double residual(const Fit& f, const Eigen::Vector3d& x) {
  const Eigen::Vector3d v = x - f.axis.point;
  return (v - v.dot(f.axis.direction) * f.axis.direction).norm() - f.radius;
}

// Algebraic (Kasa) circle of the points projected along d: minimises sum (|q|^2 + D qx + E qy + F)^2.
Fit kasa(const Points3& p, const Eigen::Vector3d& d) {
  const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& x : p) {
    const Eigen::Vector3d row(x.dot(e1), x.dot(e2), 1.0);
    const double rhs = -(row.x() * row.x() + row.y() * row.y());
    a += row * row.transpose();
    b += row * rhs;
  }
  const Eigen::Vector3d s = a.ldlt().solve(b);
  const double cx = -s.x() / 2, cy = -s.y() / 2;
  Fit f;
  f.axis.direction = d;
  f.axis.point = cx * e1 + cy * e2;
  f.radius = std::sqrt(std::max(0.0, cx * cx + cy * cy - s.z()));
  return f;
}

// Gauss-Newton with Levenberg damping on sum (|(x - p) x d| - r)^2: tilt of d (2), shift of p (2), r.
Fit leastSquares(const Points3& p, Fit f) {
  double lambda = 1e-3;
  const auto sse = [&](const Fit& g) {
    double s = 0;
    for (const auto& x : p) s += residual(g, x) * residual(g, x);
    return s;
  };
  double current = sse(f);
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector3d d = f.axis.direction, e1 = d.unitOrthogonal(), e2 = d.cross(e1);
    Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> jte = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& x : p) {
      const Eigen::Vector3d v = x - f.axis.point;
      const double t = v.dot(d);
      const Eigen::Vector3d w = v - t * d;
      const double rho = w.norm();
      if (rho == 0.0) continue;
      const Eigen::Vector3d u = w / rho;
      Eigen::Matrix<double, 5, 1> j;
      j << -t * u.dot(e1), -t * u.dot(e2), -u.dot(e1), -u.dot(e2), -1.0;
      jtj += j * j.transpose();
      jte += j * (rho - f.radius);
    }
    Eigen::Matrix<double, 5, 5> a = jtj;
    a.diagonal() *= 1.0 + lambda;
    const Eigen::Matrix<double, 5, 1> delta = a.ldlt().solve(-jte);
    Fit trial;
    trial.axis.direction = (d + delta[0] * e1 + delta[1] * e2).normalized();
    trial.axis.point = f.axis.point + delta[2] * e1 + delta[3] * e2;
    trial.radius = f.radius + delta[4];
    const double next = sse(trial);
    if (next <= current) {
      const bool done = current - next <= 1e-12 * current;
      f = trial;
      current = next;
      lambda = std::max(lambda / 10, 1e-9);
      if (done) break;
    } else {
      lambda *= 10;
      if (lambda > 1e9) break;
    }
  }
  return f;
}

double mad(std::vector<double> e) {
  for (double& v : e) v = std::abs(v);
  std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
  return e[e.size() / 2];
}

// The outer side surface of `f`: points whose normal (turned towards the camera at the origin, as PCL's
// NormalEstimation turns it) is within 60 degrees of perpendicular to the axis and points away from it. A
// cup's inside seen through its opening faces the camera too, so its normals point towards the axis: on the
// upright mugs of learn33, 39 and 44 the inside arc is at r 33.3 mm and the outside at 41.6 mm (an 8 mm
// wall), and one fit of both settles at 36 mm, between them; the same mugs upside down (learn38) read 41-42
// mm.
Points3 outerSide(const Points3& p, const Points3& n, const Fit& f) {
  Points3 side;
  const Eigen::Vector3d d = f.axis.direction.normalized();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(n[i].dot(d)) >= 0.5) continue;
    const Eigen::Vector3d v = p[i] - f.axis.point;
    if (n[i].dot(v - v.dot(d) * d) <= 0.0) continue;
    side.push_back(p[i]);
  }
  return side;
}

// The object's own cylinder. Candidate axes: the table normal and 36 directions in the table's plane; for
// each, the side points (normal within 30 degrees of perpendicular to it) and their algebraic circle; the
// axis whose circle holds most side points within 3 mm is refined by least squares on the outer side
// points (outerSide) of the current fit, trimmed to 2.5 robust sigmas (at least 1 mm), five times.
ObjectTruth fitObject(const Points3& p, const Points3& n, const Eigen::Vector3d& table_normal) {
  std::vector<Eigen::Vector3d> axes = {table_normal};
  const Eigen::Vector3d t1 = table_normal.unitOrthogonal(), t2 = table_normal.cross(t1);
  for (int k = 0; k < 36; ++k) axes.push_back(std::cos(k * M_PI / 36) * t1 + std::sin(k * M_PI / 36) * t2);
  Fit best;
  Points3 best_side;
  std::size_t best_count = 0;
  for (const auto& d : axes) {
    Points3 side;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(n[i].dot(d)) < 0.5) side.push_back(p[i]);
    if (side.size() < 20) continue;
    const Fit f = kasa(side, d);
    std::size_t count = 0;
    for (const auto& x : side) count += std::abs(residual(f, x)) < 0.003;
    if (count > best_count) {
      best_count = count;
      best = f;
      best_side = side;
    }
  }
  ObjectTruth t;
  t.points = p.size();
  if (best_count == 0) return t;
  Points3 kept = outerSide(p, n, best);
  for (int round = 0; round < 5 && kept.size() >= 20; ++round) {
    best = leastSquares(kept, best);
    const Points3 side = outerSide(p, n, best);
    std::vector<double> e;
    for (const auto& x : side) e.push_back(residual(best, x));
    const double cut = std::max(0.001, 2.5 * 1.4826 * mad(e));
    kept.clear();
    for (const auto& x : side)
      if (std::abs(residual(best, x)) <= cut) kept.push_back(x);
  }
  double sse = 0;
  for (const auto& x : kept) sse += residual(best, x) * residual(best, x);
  t.axis = best.axis;
  t.radius = best.radius;
  t.side_fraction = static_cast<double>(kept.size()) / static_cast<double>(p.size());
  t.rms = std::sqrt(sse / static_cast<double>(std::max<std::size_t>(kept.size(), 1)));
  return t;
}

Points3 normalsOf(const Points3& p) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& x : p) cloud->push_back(pcl::PointXYZ(float(x.x()), float(x.y()), float(x.z())));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  ne.setKSearch(20);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  Points3 out;
  for (const auto& q : normals) out.emplace_back(q.normal_x, q.normal_y, q.normal_z);
  return out;
}

}  // namespace

std::vector<std::size_t> OsdScene::objectsOnly() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (object[i] >= 2) out.push_back(i);
  return out;
}

std::size_t OsdScene::cylinders() const {
  return static_cast<std::size_t>(
      std::count_if(truths.begin(), truths.end(), [](const ObjectTruth& t) { return t.cylinder; }));
}

std::vector<std::string> osdSceneNames() {
  std::vector<std::string> out;
  for (int k = 33; k <= 44; ++k) out.push_back("learn" + std::to_string(k));
  return out;
}

OsdScene loadOsdScene(const std::string& dir, const std::string& name) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  const std::string path = dir + "/" + name + ".pcd";
  if (pcl::io::loadPCDFile(path, cloud) != 0) throw std::runtime_error("cannot read " + path);
  OsdScene scene;
  scene.name = name;
  std::map<int, Points3> members;
  for (const auto& q : cloud) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const int label = q.label < 10 ? (q.label == 0 ? 0 : 1) : static_cast<int>(q.label / 10);
    scene.points.emplace_back(q.x, q.y, q.z);
    scene.object.push_back(label);
    members[label].push_back(scene.points.back());
  }
  if (members[1].size() < 100) throw std::runtime_error(path + ": no table labels");
  const Eigen::Vector3d table_normal = planeNormal(members[1]);
  const auto hand = kCylinders.find(name);
  for (const auto& [label, p] : members) {
    if (label < 2) continue;
    ObjectTruth t = fitObject(p, normalsOf(p), table_normal);
    t.object = label;
    t.cylinder = hand != kCylinders.end() && hand->second.count(label) > 0;
    scene.truths.push_back(t);
  }
  return scene;
}

Score scoreCylinder(const OsdScene& scene, const Reported& r, const std::vector<std::size_t>* subset) {
  Score s;
  std::map<int, std::size_t> count;
  for (const std::size_t i : r.inliers) ++count[scene.object[subset ? (*subset)[i] : i]];
  if (count.empty()) return s;
  const auto top = std::max_element(count.begin(), count.end(),
                                    [](const auto& a, const auto& b) { return a.second < b.second; });
  s.object = top->first;
  s.on_object = static_cast<double>(top->second) / static_cast<double>(r.inliers.size());
  const auto truth = std::find_if(scene.truths.begin(), scene.truths.end(),
                                  [&](const ObjectTruth& t) { return t.object == s.object; });
  if (truth == scene.truths.end()) return s;
  s.radius_error = std::abs(r.radius - truth->radius);
  s.axis_error_deg =
      std::acos(std::min(1.0, std::abs(r.axis.direction.normalized().dot(truth->axis.direction)))) * 180 /
      M_PI;
  s.hit = truth->cylinder && s.on_object >= 0.6 && s.radius_error <= 0.005 && s.axis_error_deg <= 5.0;
  return s;
}

}  // namespace spacecurve::bench
