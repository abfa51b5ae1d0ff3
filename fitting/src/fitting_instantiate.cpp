// The one place where the PCL-style fitting classes are instantiated for the common point types.
#include "spacecurve/fitting/impl/cylinder_segmentation.hpp"

namespace spacecurve::fitting {
template class CylinderSegmentation<pcl::PointXYZ>;
template class CylinderSegmentation<pcl::PointXYZI>;
template class CylinderSegmentation<pcl::PointXYZRGB>;
template class CylinderSegmentation<pcl::PointNormal>;
}  // namespace spacecurve::fitting
