// The one place where the PCL-style filters are instantiated for the common point types.
#include "spacecurve/filters/impl/duplicate_merge.hpp"
#include "spacecurve/filters/impl/surface_distance_filter.hpp"

namespace spacecurve::filters {
template class DuplicateMerge<pcl::PointXYZ>;
template class DuplicateMerge<pcl::PointXYZI>;
template class DuplicateMerge<pcl::PointXYZRGB>;
template class DuplicateMerge<pcl::PointNormal>;
template class SurfaceDistanceFilter<pcl::PointXYZ>;
template class SurfaceDistanceFilter<pcl::PointXYZI>;
template class SurfaceDistanceFilter<pcl::PointXYZRGB>;
template class SurfaceDistanceFilter<pcl::PointNormal>;
}  // namespace spacecurve::filters
