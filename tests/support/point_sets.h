#pragma once
// An io::PointSet of given points, as a reader would return it for one file (one group).
#include "spacecurve/io/point_set.h"

namespace spacecurve::test {

inline io::PointSet toSet(const Points3& points) {
  io::PointSet set;
  set.points = points;
  return set;
}

}  // namespace spacecurve::test
