#pragma once
/// \file planner.h
/// \brief The whole pipeline, from read points to poses, composed from the stages' own functions.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "spacecurve/common/types.h"
#include "spacecurve/curves/angle_ordering.h"
#include "spacecurve/filters/merge_duplicates.h"
#include "spacecurve/filters/radial_outlier_rule.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/fitting/spline_fitting.h"
#include "spacecurve/io/point_set.h"
#include "spacecurve/poses/pose.h"

namespace spacecurve::planner {

/// The method. `kRobust` (default) recovers the cylinder's axis; `kPaper` assumes it is the z axis.
enum class Method { kRobust, kPaper };
Method parseMethod(const std::string& name);
const char* toString(Method m);

/// \brief Every option of a plan, with the paper's values as defaults.
struct PlannerConfig {
  Method method = Method::kRobust;
  fitting::CylinderFitConfig cylinder;     ///< kRobust: the axis recovery; its inliers are the targets
  filters::RadialOutlierConfig outliers;   ///< kPaper: radial outlier rule about z
  filters::DuplicateMergeConfig duplicates;
  curves::Closure closure = curves::Closure::kAuto;
  double max_closing_gap = 3.0;            ///< see curves::AngleOrderingConfig
  fitting::Parameterization parameterization = fitting::Parameterization::kCentripetal;
  int subdivisions = 10;                   ///< equal parameter steps between targets (the paper: 10)
  std::size_t min_targets = 4;             ///< fewer distinct targets after cleaning is an error

  /// \throws ConfigError for a value out of range.
  void validate() const;
};

/// \brief One removed outlier, for the report.
struct RemovedOutlier {
  std::size_t index;  ///< in the input
  Eigen::Vector3d point;
  double deviation;   ///< kPaper: radius about z minus the median; kRobust: signed distance to the surface
  double sigmas;      ///< |deviation| / robust sigma
};

/// \brief What each stage did.
struct PlanReport {
  std::string input;
  Method method = Method::kPaper;
  std::size_t points_read = 0, groups = 1, nan_dropped = 0;
  filters::RadialOutlierConfig outlier_rule;          ///< kPaper
  double median_radius = 0.0, radius_sigma = 0.0;     ///< kPaper
  double outlier_threshold = 0.0;                     ///< largest deviation kept
  std::optional<fitting::CylinderModel> cylinder;     ///< kRobust: the recovered cylinder
  std::size_t cylinder_hypotheses = 0;
  /// kRobust: angle between each pose's normal and eq. (3)'s z-axis projection at the same point.
  double max_normal_difference_deg = 0.0, median_normal_difference_deg = 0.0;
  std::vector<RemovedOutlier> outliers;
  double merge_radius = 0.0, target_spacing = 0.0;
  bool merge_radius_automatic = false;
  std::size_t duplicates_merged = 0;
  std::vector<std::vector<std::size_t>> merged_groups;  ///< input indices merged into one target
  std::size_t targets = 0;
  bool closed = false;
  double largest_gap = 0.0, median_step = 0.0;
  fitting::Parameterization parameterization = fitting::Parameterization::kCentripetal;
  int subdivisions = 10;
  std::size_t poses = 0;
  double arc_length = 0.0;
  std::string tangent = "forward-difference";
  std::string normal = "z-axis";
  double max_tangent_correction_deg = 0.0;
};

/// \brief The poses, the ordered targets they pass through, and the report.
struct PlanResult {
  std::vector<poses::Pose> poses;
  Points3 targets;  ///< the cleaned targets in travel order (pose rows with u = 0 sit on them)
  PlanReport report;
};

/// \brief Runs the pipeline of DESIGN.md on `input`.
/// \code
///   auto input = spacecurve::io::readPoints("samples/seed_table1.tsv");
///   auto result = spacecurve::planner::plan(input, {});
///   // result.poses.size() == 520, result.report.closed == true
/// \endcode
/// \throws ConfigError for a bad config, DataError when the points cannot be planned.
PlanResult plan(const io::PointSet& input, const PlannerConfig& config = {});

/// The report as a JSON document (pretty-printed, keys in a fixed order).
std::string reportToJson(const PlanReport& report);

}  // namespace spacecurve::planner
