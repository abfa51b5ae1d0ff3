#pragma once

#include <cmath>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/curve_ordering_estimator.h"

namespace spacecurve::curves {

template <typename PointT>
CurveOrderingResult CurveOrdering<PointT>::compute() {
  if (!this->initCompute()) throw DataError("CurveOrdering: no input cloud");
  Points3 points;
  pcl::Indices source;
  for (const auto index : *this->indices_) {
    const PointT& p = (*this->input_)[index];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    points.emplace_back(p.x, p.y, p.z);
    source.push_back(index);
  }
  CurveOrderingResult result = orderAlongCurve(points, config_);
  for (auto& i : result.order.order) i = static_cast<std::size_t>(source[i]);
  this->deinitCompute();
  return result;
}

template <typename PointT>
bool CurveOrdering<PointT>::compute(pcl::Indices& order) {
  const CurveOrderingResult result = compute();
  order.assign(result.order.order.begin(), result.order.order.end());
  return result.order.closed;
}

}  // namespace spacecurve::curves
