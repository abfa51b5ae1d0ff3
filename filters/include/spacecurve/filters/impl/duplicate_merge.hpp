#pragma once

#include <cmath>

#include <pcl/common/centroid.h>

#include "spacecurve/filters/duplicate_merge.h"

namespace spacecurve::filters {

template <typename PointT>
void DuplicateMerge<PointT>::applyFilter(PointCloud& output) {
  Points3 points;
  pcl::Indices source;  // input index of each point handed to the core
  points.reserve(this->indices_->size());
  source.reserve(this->indices_->size());
  for (const auto index : *this->indices_) {
    const PointT& p = (*this->input_)[index];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    points.emplace_back(p.x, p.y, p.z);
    source.push_back(index);
  }
  result_ = mergeDuplicates(points, config_);
  clusters_.assign(result_.clusters.size(), {});
  output.clear();
  output.reserve(result_.clusters.size());
  for (std::size_t c = 0; c < result_.clusters.size(); ++c) {
    pcl::CentroidPoint<PointT> centroid;
    for (const std::size_t member : result_.clusters[c]) {
      centroid.add((*this->input_)[source[member]]);
      clusters_[c].push_back(source[member]);
    }
    PointT merged;
    centroid.get(merged);
    output.push_back(merged);
  }
  output.width = static_cast<std::uint32_t>(output.size());
  output.height = 1;
  output.is_dense = true;
}

}  // namespace spacecurve::filters
