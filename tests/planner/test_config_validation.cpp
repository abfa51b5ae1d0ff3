// A library caller's config is checked as strictly as the command line's options (issue 17): a NaN, an
// infinity or a negative length in any numeric parameter is a ConfigError before any work, never a silent
// "off" (every comparison with NaN is false, so `x < 0` alone lets it through).
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/planner/planner.h"

namespace spacecurve::planner {
namespace {

TEST(PlannerConfigValidation, NonFiniteAndNegativeParametersAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::string, std::function<void(PlannerConfig&, double)>>> parameters = {
      {"sampling.step", [](PlannerConfig& c, double v) { c.sampling.step = v; }},
      {"sampling.chord_tolerance", [](PlannerConfig& c, double v) { c.sampling.chord_tolerance = v; }},
      {"cylinder.distance_threshold", [](PlannerConfig& c, double v) { c.cylinder.distance_threshold = v; }},
      {"cylinder.radius_min", [](PlannerConfig& c, double v) { c.cylinder.radius_min = v; }},
      {"cylinder.radius_max", [](PlannerConfig& c, double v) { c.cylinder.radius_max = v; }},
      {"max_angle_deg", [](PlannerConfig& c, double v) { c.max_angle_deg = v; }},
      {"outliers.max_sigmas", [](PlannerConfig& c, double v) { c.outliers.max_sigmas = v; }},
      {"duplicates.radius", [](PlannerConfig& c, double v) { c.duplicates.radius = v; }},
      {"duplicates.spacing_fraction", [](PlannerConfig& c, double v) { c.duplicates.spacing_fraction = v; }},
      {"max_closing_gap", [](PlannerConfig& c, double v) { c.max_closing_gap = v; }},
      {"max_gap", [](PlannerConfig& c, double v) { c.max_gap = v; }},
      {"tolerance", [](PlannerConfig& c, double v) { c.tolerance = v; }},
      {"max_tangent_error_deg", [](PlannerConfig& c, double v) { c.max_tangent_error_deg = v; }},
      {"sharp_turns.max_frame_turn_deg",
       [](PlannerConfig& c, double v) { c.sharp_turns.max_frame_turn_deg = v; }},
      {"sharp_turns.min_radius_ratio",
       [](PlannerConfig& c, double v) { c.sharp_turns.min_radius_ratio = v; }},
  };
  EXPECT_NO_THROW(PlannerConfig{}.validate());
  for (const auto& [name, set] : parameters)
    for (const double bad : {nan, inf, -inf, -1.0}) {
      SCOPED_TRACE(name + " = " + std::to_string(bad));
      PlannerConfig config;
      set(config, bad);
      EXPECT_THROW(config.validate(), ConfigError);
    }
  for (const double bad : {0.0, 90.0, 120.0}) {  // a tangent limit is an angle in (0, 90)
    PlannerConfig config;
    config.max_tangent_error_deg = bad;
    EXPECT_THROW(config.validate(), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace spacecurve::planner
