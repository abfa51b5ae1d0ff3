#include "spacecurve/common/kd_tree.h"

#include <cmath>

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
  impl_->tree.radiusSearch(query.data(), radius * radius, matches, params);
  out.reserve(matches.size());
  for (const auto& [index, squared] : matches) out.push_back({index, std::sqrt(squared)});
  return out;
}

}  // namespace spacecurve
