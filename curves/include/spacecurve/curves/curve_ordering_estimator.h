#pragma once
/// \file curve_ordering_estimator.h
/// \brief PCL-style curve ordering over curves::orderAlongCurve.

#include <pcl/pcl_base.h>
#include <pcl/point_types.h>

#include "spacecurve/curves/curve_ordering.h"
#include "spacecurve/common/point_types.h"

namespace spacecurve::curves {

/// \brief CurveOrdering puts unordered points (targets, laser-line samples) in travel order along the
/// curve they sample, and tells whether it closes.
/// \code
///   spacecurve::curves::CurveOrdering<pcl::PointXYZ> ordering;
///   ordering.setInputCloud(cloud);
///   ordering.setAxis({axis_point, axis_direction});  // optional: travel counter-clockwise about it
///   pcl::Indices order;
///   const bool closed = ordering.compute(order);   // order[j]: index into the cloud of the j-th point
/// \endcode
template <typename PointT>
class CurveOrdering : public pcl::PCLBase<PointT> {
 public:
  void setClosure(Closure closure) { config_.closure = closure; }
  void setAxis(const Axis& axis) { config_.axis = axis; }
  /// Several separate curves: order the largest (default: throw DataError naming them).
  void setKeepLargest(bool keep) { config_.keep_largest = keep; }
  void setConfig(const CurveOrderingConfig& config) { config_ = config; }
  const CurveOrderingConfig& getConfig() const { return config_; }

  /// \brief The ordering with indices into the input cloud; non-finite points are left out.
  CurveOrderingResult compute();
  /// \brief PCL's shape: `order` receives indices into the input cloud; returns whether the curve closes.
  bool compute(pcl::Indices& order);

 private:
  CurveOrderingConfig config_;
};

#define SPACECURVE_DECLARE_CURVE_ORDERING(T) extern template class CurveOrdering<T>;
SPACECURVE_FOR_EACH_POINT_TYPE(SPACECURVE_DECLARE_CURVE_ORDERING)
#undef SPACECURVE_DECLARE_CURVE_ORDERING

}  // namespace spacecurve::curves
