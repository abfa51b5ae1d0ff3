#pragma once
/// \file cylinder_segmentation.h
/// \brief PCL-style cylinder segmentation over fitting::fitCylinder.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>
#include <pcl/point_types.h>

#include "spacecurve/common/last_failure.h"
#include "spacecurve/common/point_types.h"
#include "spacecurve/fitting/cylinder_fit.h"

namespace spacecurve::fitting {

/// \brief One cylinder of a cloud: its model and its inliers, indices into the input cloud.
struct CylinderSegment {
  CylinderModel model;        ///< the cylinder
  pcl::PointIndices inliers;  ///< its inliers, indices into the input cloud
};

/// \brief CylinderSegmentation recovers the cylinder that most points of a cloud lie on.
/// \details Unlike `pcl::SACSegmentationFromNormals` with `SACMODEL_CYLINDER`, it needs no normals: sparse
/// target points on one curve (the paper's Table 1) are enough. Normals, where given (setInputNormals, or a
/// point type with normals such as `pcl::PointNormal`), are used for 2-point hypotheses; dense clouds without
/// them get normals estimated on the scoring subsample. The refinement is geometric least squares on the
/// inliers (a scan's: its side points, trimmed; seen from setViewPoint, the side facing it). Non-finite
/// points are skipped. The defaults are those of `spacecurve plan` (CylinderFitConfig). As PCL's classes, a
/// failure gives an empty result (no inliers, no coefficients) and getLastFailure() says why; nothing is
/// thrown. \code
///   spacecurve::fitting::CylinderSegmentation<pcl::PointXYZ> seg;
///   seg.setInputCloud(cloud);
///   seg.setRadiusLimits(0.02, 0.1);
///   seg.setAxisPrior(Eigen::Vector3d::UnitZ(), 20.0);
///   pcl::PointIndices inliers;
///   pcl::ModelCoefficients coefficients;  // as SACMODEL_CYLINDER's: point on axis, axis direction, radius
///   seg.segment(inliers, coefficients);
///   if (inliers.indices.empty()) std::cerr << seg.getLastFailure() << "\n";
/// \endcode
template <typename PointT>
class CylinderSegmentation : public pcl::PCLBase<PointT>, public LastFailure {
 public:
  using Ptr = std::shared_ptr<CylinderSegmentation<PointT>>;             ///< shared pointer, as PCL's classes
  using ConstPtr = std::shared_ptr<const CylinderSegmentation<PointT>>;  ///< shared pointer to const
  using PointCloudN = pcl::PointCloud<pcl::Normal>;            ///< normals given with setInputNormals()
  using PointCloudNConstPtr = typename PointCloudN::ConstPtr;  ///< shared pointer to const normals

  /// Inlier distance; 0 (default) is automatic (see CylinderFitConfig::distance_threshold).
  void setDistanceThreshold(double threshold) { config_.distance_threshold = threshold; }
  double getDistanceThreshold() const { return config_.distance_threshold; }  ///< see setDistanceThreshold()
  /// Accepted radius range; a `max` of 0 means the cloud's bounding-box diagonal (without normals, up to 5
  /// times it for a short arc: CylinderFitResult::planar_arc, wide_radius).
  void setRadiusLimits(double min, double max) {
    config_.radius_min = min;
    config_.radius_max = max;
  }
  /// The axis must lie within `max_angle_deg` of `direction` (either sign).
  void setAxisPrior(const Eigen::Vector3d& direction, double max_angle_deg) {
    config_.axis_prior = direction;
    config_.axis_prior_max_angle_deg = max_angle_deg;
  }
  /// see CylinderFitConfig::max_iterations
  void setMaxIterations(int iterations) { config_.max_iterations = iterations; }
  int getMaxIterations() const { return config_.max_iterations; }  ///< see setMaxIterations()
  void setSeed(std::uint64_t seed) { config_.seed = seed; }        ///< Random seed: same seed, same result.
  void setNumberOfThreads(int threads) { config_.num_threads = threads; }  ///< OpenMP threads; 0 = all.
  /// The sensor origin the cloud was taken from (see CylinderFitConfig::viewpoint); as
  /// pcl::NormalEstimation::setViewPoint. Not set by default.
  void setViewPoint(float vpx, float vpy, float vpz) { config_.viewpoint = Eigen::Vector3d(vpx, vpy, vpz); }
  /// Every option at once.
  void setConfig(const CylinderFitConfig& config) { config_ = config; }
  const CylinderFitConfig& getConfig() const { return config_; }  ///< The options in force.

  /// \brief Normals of the input cloud, one per point (as `pcl::NormalEstimation` gives them); they take the
  /// place of the point type's own. A point whose normal is not finite and non-zero is skipped.
  void setInputNormals(const PointCloudNConstPtr& normals) { normals_ = normals; }
  PointCloudNConstPtr getInputNormals() const { return normals_; }  ///< see setInputNormals()
  /// Whether normals (setInputNormals, or the point type's) are used; default true. False fits the points
  /// alone, e.g. a `pcl::PointNormal` cloud read from a file without normals.
  void setUseNormals(bool use) { use_normals_ = use; }
  bool getUseNormals() const { return use_normals_; }  ///< see setUseNormals()

  /// \brief PCL's shape: `inliers` receives indices into the input cloud, `model` the cylinder.
  void segment(pcl::PointIndices& inliers, CylinderModel& model);
  /// \brief PCL's `SACMODEL_CYLINDER` layout: `coefficients.values` = point on the axis (x, y, z; the one
  /// nearest the inliers' centroid), unit axis direction (x, y, z), radius.
  void segment(pcl::PointIndices& inliers, pcl::ModelCoefficients& coefficients);
  /// \brief The result as a value; inlier indices refer to the input cloud. Empty inliers on failure.
  CylinderFitResult segment();
  /// \brief Every cylinder found (fitting::fitCylinders), best first, at most `max_cylinders`, each with
  /// its inliers as PCL indices into the input cloud; a point is an inlier of one cylinder at most.
  /// \code
  ///   for (const auto& c : seg.segmentAll()) std::cout << c.model.radius << " " << c.inliers.indices.size()
  ///   << "\n";
  /// \endcode
  std::vector<CylinderSegment> segmentAll(std::size_t max_cylinders = 100);

 private:
  /// The finite points (with their normals where used) and the cloud index of each.
  bool collect(Points3& points, Points3& normals, pcl::Indices& source);

  CylinderFitConfig config_;
  PointCloudNConstPtr normals_;
  bool use_normals_ = true;
};

/// PCL's 7 cylinder coefficients of `model`: axis point, axis direction, radius.
inline pcl::ModelCoefficients toModelCoefficients(const CylinderModel& model) {
  pcl::ModelCoefficients coefficients;
  const Eigen::Vector3d& p = model.axis.point;
  const Eigen::Vector3d d = model.axis.direction.normalized();
  for (const double v : {p.x(), p.y(), p.z(), d.x(), d.y(), d.z(), model.radius})
    coefficients.values.push_back(static_cast<float>(v));
  return coefficients;
}

}  // namespace spacecurve::fitting

#ifdef PCL_NO_PRECOMPILE
#include "spacecurve/fitting/impl/cylinder_segmentation.hpp"
#else
namespace spacecurve::fitting {
#define SPACECURVE_DECLARE_CYLINDER_SEGMENTATION(T) extern template class CylinderSegmentation<T>;
SPACECURVE_FOR_EACH_POINT_TYPE(SPACECURVE_DECLARE_CYLINDER_SEGMENTATION)
#undef SPACECURVE_DECLARE_CYLINDER_SEGMENTATION
}  // namespace spacecurve::fitting
#endif
