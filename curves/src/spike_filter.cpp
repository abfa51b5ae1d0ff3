#include "spacecurve/curves/spike_filter.h"

#include <algorithm>
#include <cmath>

namespace spacecurve::curves {
namespace {

// An open curve's end p, with the next two targets q and r: its distance from the line r -> q where the
// step q -> p leaves that line by over min_end_turn_deg and the distance exceeds both min_height and
// |q r| (a smooth end stays within about kappa |q p|^2 / 2 of it); else 0.
double endHeight(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                 const SpikeConfig& config) {
  const Eigen::Vector3d line = q - r, step = p - q;
  const double len = line.norm(), out = step.norm();
  if (!(len > 0.0) || !(out > 0.0)) return 0.0;
  const Eigen::Vector3d u = line / len;
  if (u.dot(step) / out > std::cos(config.min_end_turn_deg * M_PI / 180.0)) return 0.0;
  const double h = (step - step.dot(u) * u).norm();
  return h > config.min_height && h > len ? h : 0.0;
}

}  // namespace

std::vector<std::size_t> findSpikes(const Points3& ordered, bool closed, const SpikeConfig& config) {
  const std::size_t n = ordered.size();
  std::vector<std::size_t> out;
  if (n < (closed ? 4u : 3u)) return out;
  const double cos_limit = std::cos((180.0 - config.min_turn_deg) * M_PI / 180.0);
  std::vector<double> height(n, 0.0);  // 0: no spike
  for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const Eigen::Vector3d& a = ordered[(i + n - 1) % n];
    const Eigen::Vector3d& p = ordered[i];
    const Eigen::Vector3d& b = ordered[(i + 1) % n];
    const Eigen::Vector3d in = p - a, back = b - p;
    if (!(in.norm() > 0.0) || !(back.norm() > 0.0)) continue;
    // Turning back: the outgoing step points against the incoming one.
    if (-in.normalized().dot(back.normalized()) < cos_limit) continue;
    const Eigen::Vector3d chord = b - a;
    const double len = chord.norm();
    const double t = len > 0.0 ? std::clamp((p - a).dot(chord) / (len * len), 0.0, 1.0) : 0.0;
    const double h = (p - (a + t * chord)).norm();
    if (h > config.min_height && h > len) height[i] = h;
  }
  if (!closed && n >= 4 && config.min_end_turn_deg < 180.0) {
    height[0] = endHeight(ordered[0], ordered[1], ordered[2], config);
    height[n - 1] = endHeight(ordered[n - 1], ordered[n - 2], ordered[n - 3], config);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(height[i] > 0.0)) continue;
    const std::size_t next = (i + 1) % n;
    if (height[next] > height[i] && (closed || i + 1 < n)) continue;  // the higher of two in a row
    if (!out.empty() && out.back() + 1 == i && height[out.back()] >= height[i]) continue;
    if (!out.empty() && out.back() + 1 == i) out.pop_back();
    out.push_back(i);
  }
  // Closed: n - 1 and 0 are neighbours too, and the loop met 0 before its predecessor: keep the higher
  // (of equal ones n - 1, which comes first in travel, as above).
  if (closed && out.size() >= 2 && out.front() == 0 && out.back() == n - 1) {
    if (height[n - 1] >= height[0])
      out.erase(out.begin());
    else
      out.pop_back();
  }
  return out;
}

}  // namespace spacecurve::curves
