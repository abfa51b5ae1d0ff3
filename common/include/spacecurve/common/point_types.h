#pragma once
/// \file point_types.h
/// \brief The one list of PCL point types that every PCL-style spacecurve class is instantiated for.
/// \details The `*_instantiate.cpp` files instantiate each class for every type of the list, the headers
/// declare those instantiations `extern`, and the typed tests run over the same list, so adding a type
/// here adds it everywhere. Types with normals (`pcl::PointNormal`) have them used where that helps
/// (cylinder segmentation's 2-point hypotheses).
/// \code
///   #include "spacecurve/common/point_types.h"
///   #define INSTANTIATE(T) template class MyClass<T>;
///   SPACECURVE_FOR_EACH_POINT_TYPE(INSTANTIATE)
///   using PointTypes = ::testing::Types<SPACECURVE_POINT_TYPES>;  // gtest typed tests
/// \endcode

#include <pcl/point_types.h>

/// The point types, comma-separated: a type list, e.g. for gtest typed tests.
#define SPACECURVE_POINT_TYPES pcl::PointXYZ, pcl::PointXYZI, pcl::PointXYZRGB, pcl::PointNormal

/// Expands `MACRO(T)` once for every point type of SPACECURVE_POINT_TYPES.
#define SPACECURVE_FOR_EACH_POINT_TYPE(MACRO) \
  MACRO(pcl::PointXYZ)                        \
  MACRO(pcl::PointXYZI)                       \
  MACRO(pcl::PointXYZRGB)                     \
  MACRO(pcl::PointNormal)
