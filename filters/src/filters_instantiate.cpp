// The one place where the PCL-style filters are instantiated for the common point types.
#include "spacecurve/filters/impl/duplicate_merge.hpp"

namespace spacecurve::filters {
template class DuplicateMerge<pcl::PointXYZ>;
template class DuplicateMerge<pcl::PointXYZI>;
template class DuplicateMerge<pcl::PointXYZRGB>;
template class DuplicateMerge<pcl::PointNormal>;
}  // namespace spacecurve::filters
