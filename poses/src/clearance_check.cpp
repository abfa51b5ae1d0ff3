#include "spacecurve/poses/clearance_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "spacecurve/common/error.h"
#include "spacecurve/common/parallel.h"

namespace spacecurve::poses {

double ClearanceConfig::contactRadius(double resolution) const {
  return contact_clearance > 0.0 ? contact_clearance : tool_radius + std::sqrt(3.0) * resolution;
}

namespace {
std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

void ClearanceConfig::validate() const {
  if (!(tool_radius > 0.0) || !std::isfinite(tool_radius))
    throw ConfigError("--tool-radius " + number(tool_radius) + ": expected a radius > 0 (input units)");
  if (!(tool_length > 0.0) || !std::isfinite(tool_length))
    throw ConfigError("--tool-length " + number(tool_length) + ": expected a length > 0 (input units)");
  if (!(contact_clearance >= 0.0) || !std::isfinite(contact_clearance))
    throw ConfigError("--contact-clearance " + number(contact_clearance) +
                      ": expected a radius >= 0 (0 = tool radius + one cell diagonal)");
}

CellTest testCell(const Eigen::Vector3d& c, const Eigen::Vector3d& p, const Eigen::Vector3d& b, double tool_radius,
                  double tool_length, double contact_radius) {
  const Eigen::Vector3d v = c - p;
  if (v.squaredNorm() <= contact_radius * contact_radius) return {true, false, 0.0};
  const double t = v.dot(b);
  const double radial = (v - t * b).norm();
  const double distance = (v - std::clamp(t, 0.0, tool_length) * b).norm();
  return {false, t >= 0.0 && t <= tool_length && radial <= tool_radius, distance};
}

ClearanceCheck::ClearanceCheck(const OccupancyOctree& scene, const ClearanceConfig& config)
    : ClearanceCheck(scene.occupiedCellCentres(), scene.resolution(), config) {}

ClearanceCheck::ClearanceCheck(Points3 cell_centres, double resolution, const ClearanceConfig& config)
    : config_(config), resolution_(resolution), centres_(std::move(cell_centres)) {
  config_.validate();
  tree_ = std::make_unique<KdTree3>(centres_);
}

ClearanceCheck::~ClearanceCheck() = default;

ClearanceResult ClearanceCheck::check(const std::vector<Pose>& poses) const {
  ClearanceResult result;
  result.poses = poses.size();
  result.occupied_cells = centres_.size();
  result.resolution = resolution_;
  result.contact_radius = config_.contactRadius(resolution_);
  result.tool_radius = config_.tool_radius;
  result.tool_length = config_.tool_length;
  result.clearance.assign(poses.size(), std::numeric_limits<double>::infinity());
  std::vector<char> hit(poses.size(), 0);
  const double r = config_.tool_radius, length = config_.tool_length;
  // Balls along the axis that together hold the whole cylinder, plus the two end caps of radius r.
  const std::size_t balls = static_cast<std::size_t>(std::max(1.0, std::ceil(length / r)));
  const double step = length / static_cast<double>(balls);
  const double ball_radius = std::sqrt(r * r + 0.25 * step * step);
  parallelFor(poses.size(), config_.num_threads, [&](std::size_t i) {
    const Eigen::Vector3d p = poses[i].position();
    const Eigen::Vector3d b = poses[i].b().normalized();
    double best = std::numeric_limits<double>::infinity();
    bool inside = false;
    auto visit = [&](const Eigen::Vector3d& centre, double radius) {
      for (const KdTree3::Neighbour& n : tree_->within(centre, radius)) {
        const CellTest cell = testCell(centres_[n.index], p, b, r, length, result.contact_radius);
        if (cell.contact) continue;
        inside = inside || cell.inside;
        if (cell.distance <= r) best = std::min(best, cell.distance);
      }
    };
    for (std::size_t j = 0; j < balls; ++j) visit(p + (static_cast<double>(j) + 0.5) * step * b, ball_radius);
    visit(p, r);
    visit(p + length * b, r);
    result.clearance[i] = best;
    hit[i] = inside ? 1 : 0;
  });
  result.min_clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    result.min_clearance = std::min(result.min_clearance, result.clearance[i]);
    if (hit[i]) result.colliding.push_back({i, result.clearance[i]});
  }
  return result;
}

ClearanceResult checkClearance(const std::vector<Pose>& poses, const OccupancyOctree& scene,
                               const ClearanceConfig& config) {
  return ClearanceCheck(scene, config).check(poses);
}

}  // namespace spacecurve::poses
