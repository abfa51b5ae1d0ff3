#include "cylinder_options.h"

#include <sstream>

#include "option_checks.h"
#include "spacecurve/common/coordinate_range.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "text_lists.h"

namespace spacecurve::tools {

Eigen::Vector3d parseVector(const std::string& text, const std::string& what) {
  const std::vector<std::string> parts = splitCommas(text);
  Eigen::Vector3d v;
  bool numbers = parts.size() == 3;
  for (std::size_t k = 0; numbers && k < 3; ++k)
    numbers = parseFiniteDecimal(parts[k], v[static_cast<int>(k)]);
  if (!numbers)
    throw ConfigError(what + ": " + echoed(text) +
                      " is not three numbers; expected x,y,z (three finite decimals)");
  if (v.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw ConfigError(what + ": " + echoed(text) +
                      " is beyond the coordinate range; expected |x|, |y|, |z| at most 1e12");
  return v;
}

void addCylinderOptions(CLI::App* cmd, CylinderOptions& o) {
  fitting::CylinderFitConfig& c = o.config;
  cmd->add_option("--threshold", c.distance_threshold,
                  "Inlier distance to the cylinder; 0 = automatic (5 robust sigmas)")
      ->check(lengthValue())
      ->capture_default_str();
  cmd->add_option("--radius-min", c.radius_min, "Smallest cylinder radius accepted")
      ->check(lengthValue())
      ->capture_default_str();
  cmd->add_option("--radius-max", c.radius_max,
                  "Largest cylinder radius accepted; 0 = bounding-box diagonal (up to 5x for a short arc)")
      ->check(lengthValue())
      ->capture_default_str();
  cmd->add_option("--axis-prior", o.axis_prior, "Expected cylinder axis direction x,y,z");
  cmd->add_option("--prior-angle", c.axis_prior_max_angle_deg,
                  "Largest angle of the axis from --axis-prior, degrees")
      ->check(realIn(0.001, 90.0))
      ->capture_default_str();
  cmd->add_option("--max-iterations", c.max_iterations,
                  "RANSAC hypotheses per axis direction (pairs with normals)")
      ->check(integerIn(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--min-inliers", c.min_inlier_fraction,
                  "Smallest fraction of points on the cylinder (sparse targets and seams; a scan's cylinders "
                  "need 2% of its working sample)")
      ->check(realIn(1e-6, 1.0))
      ->capture_default_str();
  cmd->add_option("--seed", c.seed, "Random seed: same seed, same result")
      ->check(unsignedInteger())
      ->capture_default_str();
  cmd->add_option("--cylinder-near", o.cylinder_near,
                  "Of several cylinders in a scan, the one nearest x,y,z, or 'largest' (most inliers); "
                  "default: the best");
  cmd->add_option("--threads", c.num_threads, "OpenMP threads; 0 = all")
      ->check(integerIn(0, 1024))
      ->capture_default_str();
}

void finishCylinderOptions(CylinderOptions& o) {
  fitting::CylinderFitConfig& c = o.config;
  if (!o.axis_prior.empty()) c.axis_prior = parseVector(o.axis_prior, "--axis-prior");
  if (c.radius_max > 0.0 &&
      c.radius_max < c.radius_min)  // the library's message names radius_max, not the flag
    throw ConfigError("--radius-max: " + std::to_string(c.radius_max) + " is below --radius-min " +
                      std::to_string(c.radius_min) + "; expected radius-max >= radius-min (or 0)");
  if (o.cylinder_near == "largest") {
    c.choice.kind = fitting::CylinderChoice::kLargest;
  } else if (!o.cylinder_near.empty()) {
    c.choice.kind = fitting::CylinderChoice::kNearest;
    c.choice.point = parseVector(o.cylinder_near, "--cylinder-near");
  }
  c.validate();
}

}  // namespace spacecurve::tools
