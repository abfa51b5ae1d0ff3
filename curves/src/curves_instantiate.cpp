// The one place where the PCL-style curve classes are instantiated for the common point types.
#include "spacecurve/curves/impl/curve_ordering_estimator.hpp"

namespace spacecurve::curves {
template class CurveOrdering<pcl::PointXYZ>;
template class CurveOrdering<pcl::PointXYZI>;
template class CurveOrdering<pcl::PointXYZRGB>;
template class CurveOrdering<pcl::PointNormal>;
}  // namespace spacecurve::curves
