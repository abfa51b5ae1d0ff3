#pragma once
// The dense (oriented) path of fitCylinders: cylinders extracted from the working sample, each then settled
// on the full-resolution side points of its own region (the patch's axial range; see SideTest).

#include <cstddef>
#include <vector>

#include "cylinder_extraction.h"
#include "spacecurve/fitting/cylinder_fit.h"

namespace spacecurve::fitting::detail {

/// The axis direction with a positive largest-index nonzero component (z first).
Eigen::Vector3d canonicalDirection(Eigen::Vector3d d);

/// The model of `c` with its inliers (axis point nearest their centroid, rms, threshold).
CylinderModel modelOf(const Points3& points, const Cylinder& c, const InlierSet& inliers, double threshold);

/// Every cylinder of `sample` (at most `max_cylinders`), best first, settled on the side points of `points`
/// (`normals`: given, one per point, or null); a point is an inlier of the first cylinder that claims it
/// only.
std::vector<CylinderFitResult> fitScan(const Points3& points, const Points3* normals,
                                       const OrientedSample& sample, const ExtractionLimits& limits,
                                       const CylinderFitConfig& config, std::size_t max_cylinders);

}  // namespace spacecurve::fitting::detail
