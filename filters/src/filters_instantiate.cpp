// The one place where the PCL-style filters are instantiated for every type of
// SPACECURVE_POINT_TYPES (common/include/spacecurve/common/point_types.h).
#include "spacecurve/filters/impl/duplicate_merge.hpp"
#include "spacecurve/filters/impl/surface_distance_filter.hpp"

namespace spacecurve::filters {
#define SPACECURVE_INSTANTIATE_DUPLICATE_MERGE(T) template class DuplicateMerge<T>;
SPACECURVE_FOR_EACH_POINT_TYPE(SPACECURVE_INSTANTIATE_DUPLICATE_MERGE)
#define SPACECURVE_INSTANTIATE_SURFACE_DISTANCE_FILTER(T) template class SurfaceDistanceFilter<T>;
SPACECURVE_FOR_EACH_POINT_TYPE(SPACECURVE_INSTANTIATE_SURFACE_DISTANCE_FILTER)
}  // namespace spacecurve::filters
