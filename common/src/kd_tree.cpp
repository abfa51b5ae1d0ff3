#include "spacecurve/common/kd_tree.h"

#include <cmath>
#include <limits>

#include <nanoflann.hpp>

namespace spacecurve {
namespace {

struct CloudAdaptor {
  const Points3* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

/// A nanoflann result set that appends every point within the ball to `out`: no pairs, no sort.
struct VisitWithin {
  double squared_radius;
  std::vector<std::size_t>* out;
  void init() {}
  void clear() {}
  std::size_t size() const { return 0; }
  bool full() const { return true; }
  bool addPoint(double squared_distance, std::size_t index) {
    if (squared_distance <= squared_radius) out->push_back(index);
    return true;
  }
  // nanoflann keeps a point only when its distance is below worstDist(): the next double up makes that
  // "at most squared_radius", so a point exactly on the sphere counts (the searches are inclusive).
  double worstDist() const { return std::nextafter(squared_radius, std::numeric_limits<double>::infinity()); }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>,
                                                 CloudAdaptor, 3, std::size_t>;
}  // namespace

struct KdTree3::Impl {
  explicit Impl(const Points3& points)
      : adaptor{&points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    if (!points.empty()) tree.buildIndex();
  }
  CloudAdaptor adaptor;
  Tree tree;
};

KdTree3::KdTree3(const Points3& points) : impl_(std::make_unique<Impl>(points)) {}
KdTree3::~KdTree3() = default;

std::vector<KdTree3::Neighbour> KdTree3::nearest(const Eigen::Vector3d& query, std::size_t k) const {
  k = std::min(k, impl_->adaptor.points->size());
  std::vector<Neighbour> out;
  if (k == 0) return out;
  std::vector<std::size_t> indices(k);
  std::vector<double> squared(k);
  const std::size_t found = impl_->tree.knnSearch(query.data(), k, indices.data(), squared.data());
  out.reserve(found);
  for (std::size_t i = 0; i < found; ++i) out.push_back({indices[i], std::sqrt(squared[i])});
  return out;
}

std::vector<KdTree3::Neighbour> KdTree3::within(const Eigen::Vector3d& query, double radius) const {
  std::vector<Neighbour> out;
  if (impl_->adaptor.points->empty()) return out;
  std::vector<std::pair<std::size_t, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = true;
  // Inclusive: nanoflann's radius search is strict, so it gets the next double above radius^2.
  impl_->tree.radiusSearch(query.data(),
                           std::nextafter(radius * radius, std::numeric_limits<double>::infinity()), matches,
                           params);
  out.reserve(matches.size());
  for (const auto& [index, squared] : matches) out.push_back({index, std::sqrt(squared)});
  return out;
}

void KdTree3::indicesWithin(const Eigen::Vector3d& query, double radius,
                            std::vector<std::size_t>& out) const {
  out.clear();
  if (impl_->adaptor.points->empty()) return;
  VisitWithin set{radius * radius, &out};
  impl_->tree.findNeighbors(set, query.data(), nanoflann::SearchParams());
}

}  // namespace spacecurve
