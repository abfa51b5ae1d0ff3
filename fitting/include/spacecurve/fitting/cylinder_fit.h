#pragma once
/// \file cylinder_fit.h
/// \brief PCL-free cylinder recovery: robust hypotheses (RANSAC/MSAC) and a geometric least-squares
/// refinement, from sparse target points on one curve as well as from dense scans, with or without normals.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/fitting/cylinder_model.h"

namespace spacecurve::fitting {

/// \brief Which cylinder fitCylinder returns when a dense scan holds several.
struct CylinderChoice {
  /// The rule that picks one of several cylinders.
  enum Kind {
    kBest,     ///< the best: the most credited cylinder-like patch (default)
    kLargest,  ///< the one with most inliers
    kNearest,  ///< the one whose inliers' centroid is nearest `point`
  };
  Kind kind = kBest;                                ///< the rule
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< kNearest: in the input's units
};

/// The automatic inlier threshold (CylinderFitConfig::distance_threshold = 0) is this many robust sigmas
/// (1.4826 MAD) of the inliers' distances to the surface, clamped to the hypothesis scoring's range.
inline constexpr double kThresholdSigmas = 5.0;

/// The robust sigma a threshold stands for, `threshold / kThresholdSigmas`: the inliers' own for the
/// automatic threshold (unless clamped); a given threshold is read as the same multiple. The plan report's
/// outlier `sigmas` are distances in this unit.
inline double thresholdSigma(double threshold) { return threshold / kThresholdSigmas; }

/// \brief Options of fitCylinder; every length is in the input's units.
struct CylinderFitConfig {
  /// Inlier distance to the surface. 0 (default): automatic. Hypotheses are scored with 1 % of the
  /// bounding-box diagonal; after refinement the threshold becomes kThresholdSigmas robust sigmas (1.4826
  /// MAD) of the inliers' distances, re-estimated until it settles. With normals (given, or estimated for a
  /// dense scan) the inliers are those of the candidate's own patch only (connected, normals radial), not
  /// every point of the scene within the coarse distance.
  double distance_threshold = 0.0;
  double radius_min = 0.0;  ///< smallest radius accepted
  /// Largest radius accepted; 0: the bounding-box diagonal (without normals, up to 5 times it for a short
  /// arc: CylinderFitResult::planar_arc, wide_radius).
  double radius_max = 0.0;
  std::optional<Eigen::Vector3d> axis_prior;  ///< expected axis direction (sign does not matter)
  double axis_prior_max_angle_deg = 90.0;     ///< largest angle between the axis and the prior
  /// Without normals: axis directions searched (evenly spread over the hemisphere or the prior's cone).
  int directions = 2000;
  /// Cap of hypotheses: 3-point circles per direction (without normals), 2-point pairs (with normals).
  /// The adaptive stop rule `log(1 - confidence) / log(1 - w^s)` usually ends much earlier.
  int max_iterations = 1000;
  double confidence = 0.999;  ///< the adaptive stop rule's probability of having drawn an all-inlier sample
  std::uint64_t seed = 1;     ///< same seed, same input, any thread count: same result
  std::size_t max_scoring_points = 400;       ///< hypotheses are scored on a random subsample this large
  std::size_t max_refinement_points = 50000;  ///< the threshold is settled on a subsample this large
  int refinement_iterations = 50;             ///< Levenberg-Marquardt iterations per refinement
  /// Without normals (sparse targets, a seam): fewer inliers than this fraction, no cylinder found. With
  /// normals (a scan of several objects) min_cylinder_fraction of the working sample applies instead.
  double min_inlier_fraction = 0.1;
  /// Clouds of at least this many points without normals are dense: normals are estimated for the
  /// scoring subsample (PCA of `normal_neighbours` nearest points) and 2-point hypotheses are used,
  /// unless the cloud is a dense curve (a lone seam: linear within 3 hypothesis thresholds of most of
  /// 256 sampled points), which has no surface normals and takes the direction search.
  std::size_t dense_points = 5000;
  int normal_neighbours = 20;                   ///< dense clouds: points of each normal's PCA
  std::size_t max_dense_scoring_points = 2000;  ///< scoring subsample of a dense cloud
  std::size_t max_normal_tree_points = 200000;  ///< normals are estimated within a subsample this large
  double max_normal_angle_deg = 30.0;           ///< largest angle between a normal and the radial direction
  /// With normals: the oriented working sample (hypotheses, patches, connectivity) holds this many points.
  std::size_t max_sample_points = 20000;
  /// With normals: a cylinder's patch must cover at least this angle about its axis (10-degree bins).
  double min_coverage_deg = 60.0;
  /// With normals: a straight generatrix; the patch's outward normals turn along the axis by at most this
  /// (a bowl or a sphere turns them by about length / radius).
  double max_normal_turn_deg = 12.0;
  /// With normals: the rms angle between the patch's normals and its radial directions is at most this
  /// (about 12 degrees on Kinect scans of cans with normals from 20 neighbours; 15-19 on bowls).
  double max_normal_deviation_deg = 15.0;
  /// With normals: each cylinder's patch holds at least this fraction of the working sample.
  double min_cylinder_fraction = 0.02;
  /// With normals: where the scan was taken from (its sensor origin). A cylinder the viewpoint is outside of
  /// is seen from outside: points of its side that face away from the viewpoint (a cup's inside seen through
  /// its opening, millimetres within the outer wall) are not its inliers, unless under 5 % of the points near
  /// it face the viewpoint (a trough, a pipe seen from inside: the concave side is the surface). Unset: every
  /// side point counts.
  std::optional<Eigen::Vector3d> viewpoint;
  CylinderChoice choice;  ///< which cylinder fitCylinder returns of several
  int num_threads = 0;    ///< OpenMP threads; 0: all

  /// \throws ConfigError for a value out of range.
  void validate() const;
};

/// \brief The fitted model and which points are its inliers.
struct CylinderFitResult {
  CylinderModel model;               ///< the refined cylinder
  std::vector<std::size_t> inliers;  ///< indices into the input, ascending
  std::size_t hypotheses = 0;        ///< hypotheses scored
  bool used_normals = false;         ///< whether 2-point hypotheses from normals were used
  /// Without normals: the points make an arc on one plane and the cylinder is the arc's own (axis along
  /// the plane's normal through the circle's centre); its radius may then exceed the points' extent up to
  /// 5 times it where no radius_max is given (an arc of under 60 degrees is shorter than its radius).
  bool planar_arc = false;
  /// With normals: how the cylinder's patch in the working sample looks (0 without normals).
  std::size_t patch_points = 0;       ///< connected sample points with radial normals within the threshold
  double coverage_deg = 0.0;          ///< angle about the axis they cover
  double credit = 0.0;                ///< the patch's score: points, capped per direction of their normals
  double normal_deviation_deg = 0.0;  ///< rms angle between the patch's normals and the radial directions
  /// Without normals and without radius_max: no cylinder had a radius within the points' extent, and a
  /// second search up to 5 times it found one past it (a short arc of a seam that leaves its plane). Its
  /// inliers must then be 80 % of the points or more; a single short curve may lie on other cylinders too.
  bool wide_radius = false;
};

/// \brief Recovers the cylinder that most points lie on.
/// \details Without normals, a search over axis directions: for each direction the points are projected
/// onto the plane perpendicular to it and a circle is found by 3-point RANSAC with MSAC scoring (a
/// threshold widened by how far the grid direction may be off); the best directions are refined. With
/// normals (one per point, any sign), 2-point hypotheses: the axis is `n1 x n2`. Refinement is
/// Levenberg-Marquardt on `|distance to axis| - radius` over the inliers, 5 parameters (two for the
/// direction, two for the axis point, the radius), analytic Jacobian, OpenMP over points. A scan's inliers
/// are its side points (normal more than 60 degrees from the axis; seen from `viewpoint`, facing it) and its
/// final least squares is trimmed to 2.5 robust sigmas.
/// \throws DataError for fewer than 6 points; DegenerateError for collinear points or points on one
/// plane that lie on no circle; NoModelError when no hypothesis within the limits explains enough points.
/// \code
///   spacecurve::fitting::CylinderFitConfig config;
///   config.radius_min = 20; config.radius_max = 100;
///   auto fit = spacecurve::fitting::fitCylinder(points, nullptr, config);
///   std::cout << fit.model.radius << " " << fit.model.axis.direction.transpose() << "\n";
/// \endcode
CylinderFitResult fitCylinder(const Points3& points, const Points3* normals = nullptr,
                              const CylinderFitConfig& config = {});

/// \brief Every cylinder found, best first, at most `max_cylinders`; each point is an inlier of one at most.
/// \details With normals (given, or estimated for a dense scan) cylinders are extracted one after another
/// from an oriented working sample: local 2-point hypotheses, the best few distinct by axis, position and
/// radius settled into connected patches, the most credited cylinder-like patch taken and its points removed
/// (Schnabel et al. 2007's scheme, with patch evidence: radial normals, connectivity, coverage, not a
/// plane). Otherwise (sparse points, a seam) the one cylinder of fitCylinder. Radius limits and the axis
/// prior hold for each. `config.choice` is not used. Errors as fitCylinder's; NoModelError when none is
/// found.
std::vector<CylinderFitResult> fitCylinders(const Points3& points, const Points3* normals,
                                            const CylinderFitConfig& config, std::size_t max_cylinders);

}  // namespace spacecurve::fitting
