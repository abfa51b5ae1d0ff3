#pragma once

#include <cmath>

#include <pcl/filters/impl/filter_indices.hpp>

#include "spacecurve/common/error.h"
#include "spacecurve/filters/surface_distance_filter.h"

namespace spacecurve::filters {

template <typename PointT>
void SurfaceDistanceFilter<PointT>::applyFilter(pcl::Indices& indices) {
  const double limit = distance_ > 0.0 ? distance_ : model_.threshold;
  if (!(limit > 0.0)) throw ConfigError("SurfaceDistanceFilter: distance and model threshold are both 0");
  if (!(model_.axis.direction.norm() > 0.0)) throw ConfigError("SurfaceDistanceFilter: the model has no axis");
  indices.clear();
  indices.reserve(this->indices_->size());
  this->removed_indices_->clear();
  for (const auto index : *this->indices_) {
    const PointT& p = (*this->input_)[index];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    const bool near =
        finite && std::abs(model_.signedDistance(Eigen::Vector3d(p.x, p.y, p.z))) <= limit;
    if (near != this->negative_) {
      indices.push_back(index);
    } else if (this->extract_removed_indices_) {
      this->removed_indices_->push_back(index);
    }
  }
}

}  // namespace spacecurve::filters
