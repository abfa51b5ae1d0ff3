#pragma once
/// \file spline_fitting_estimator.h
/// \brief PCL-style spline fitting of an ordered cloud into a curves::CubicSpline3.

#include <pcl/pcl_base.h>
#include <pcl/point_types.h>

#include "spacecurve/common/error.h"
#include "spacecurve/fitting/spline_fitting.h"

namespace spacecurve::fitting {

/// \brief SplineFitting fits the cubic spline through (or, with a smoothing tolerance, near) the points of
/// a cloud in the order of its indices (e.g. those of curves::CurveOrdering).
/// \code
///   spacecurve::fitting::SplineFitting<pcl::PointXYZ> fitting;
///   fitting.setInputCloud(cloud);
///   fitting.setIndices(std::make_shared<pcl::Indices>(order));
///   fitting.setClosed(closed);
///   spacecurve::curves::CubicSpline3 spline = fitting.fit();
/// \endcode
template <typename PointT>
class SplineFitting : public pcl::PCLBase<PointT> {
 public:
  void setClosed(bool closed) { config_.closed = closed; }
  void setParameterization(Parameterization p) { config_.parameterization = p; }
  /// > 0: a smoothing spline that stays within this distance of every point.
  void setSmoothing(double tolerance) { smoothing_ = tolerance; }

  curves::CubicSpline3 fit() {
    if (!this->initCompute()) throw DataError("SplineFitting: no input cloud");
    Points3 points;
    for (const auto index : *this->indices_) {
      const PointT& p = (*this->input_)[index];
      points.emplace_back(p.x, p.y, p.z);
    }
    this->deinitCompute();
    if (smoothing_ > 0.0) return smoothingSpline(points, smoothing_, nullptr, config_.closed);
    return interpolateSpline(points, config_);
  }

 private:
  SplineFittingConfig config_;
  double smoothing_ = 0.0;
};

}  // namespace spacecurve::fitting
