#include "spacecurve/curves/helix_ordering.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "spacecurve/common/statistics.h"
#include "spacecurve/curves/angle_ordering.h"

namespace spacecurve::curves {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double wrapAngle(double a) {  // into (-pi, pi]
  a = std::fmod(a, kTwoPi);
  if (a > M_PI) a -= kTwoPi;
  if (a <= -M_PI) a += kTwoPi;
  return a;
}

// The circular mean of values of period `period`.
double circularMean(const std::vector<double>& values, double period) {
  double s = 0.0, c = 0.0;
  for (const double v : values) {
    s += std::sin(kTwoPi * v / period);
    c += std::cos(kTwoPi * v / period);
  }
  return std::atan2(s, c) * period / kTwoPi;
}

// The points' angles about the axis and positions along it, in the first order.
struct Cylindrical {
  std::vector<double> theta, h;
};

// The slope dh/dtheta from the steps that turn a little (a step across to the next turn turns ~0 or
// ~2 pi and rises by a pitch: its slope is an outlier the median ignores); none where h hardly follows theta.
std::optional<double> stepSlope(const Cylindrical& c) {
  const std::size_t k = c.theta.size();
  std::vector<double> slopes, rises;
  for (std::size_t q = 1; q < k; ++q) {
    const double dt = wrapAngle(c.theta[q] - c.theta[q - 1]);
    rises.push_back(std::abs(c.h[q] - c.h[q - 1]));
    if (std::abs(dt) > 1e-3 && std::abs(dt) < M_PI / 2) slopes.push_back((c.h[q] - c.h[q - 1]) / dt);
  }
  if (slopes.size() < k / 2) return std::nullopt;
  const double slope = median(slopes);
  if (!(std::abs(kTwoPi * slope) > 6.0 * median(rises))) return std::nullopt;
  return slope;
}

// Each point's turn: the one that puts it nearest the helix h = slope * angle + offset; its unrolled angle
// into `unrolled`, the largest axial distance from the helix returned.
double unroll(const Cylindrical& c, double slope, double offset, std::vector<double>& unrolled) {
  double largest = 0.0;
  unrolled.resize(c.theta.size());
  for (std::size_t q = 0; q < c.theta.size(); ++q) {
    const double turn = std::round((c.h[q] - slope * c.theta[q] - offset) / (kTwoPi * slope));
    unrolled[q] = c.theta[q] + kTwoPi * turn;
    largest = std::max(largest, std::abs(c.h[q] - slope * unrolled[q] - offset));
  }
  return largest;
}

// The least-squares line h = slope * unrolled + offset: false where it is degenerate.
bool lineFit(const std::vector<double>& unrolled, const std::vector<double>& h, double& slope,
             double& offset) {
  double st = 0.0, sh = 0.0, stt = 0.0, sth = 0.0;
  for (std::size_t q = 0; q < h.size(); ++q) {
    st += unrolled[q];
    sh += h[q];
    stt += unrolled[q] * unrolled[q];
    sth += unrolled[q] * h[q];
  }
  const double kd = static_cast<double>(h.size()), det = kd * stt - st * st;
  if (!(det > 0.0)) return false;
  slope = (kd * sth - st * sh) / det;
  offset = (sh - slope * st) / kd;
  return true;
}

}  // namespace

std::optional<HelixOrdering> orderAsHelix(const Points3& points, const Axis& axis,
                                          const std::vector<std::size_t>& order,
                                          const HelixOrderingConfig& config) {
  const std::size_t k = order.size();
  if (k < 8) return std::nullopt;
  if (!(axis.direction.norm() > 0.0)) return std::nullopt;
  const Eigen::Vector3d along = axis.direction.normalized();  // angleAbout normalises it too
  Cylindrical cyl{std::vector<double>(k), std::vector<double>(k)};
  for (std::size_t q = 0; q < k; ++q) {
    cyl.theta[q] = angleAbout(axis, points[order[q]]);
    cyl.h[q] = (points[order[q]] - axis.point).dot(along);
  }
  const std::optional<double> first_slope = stepSlope(cyl);
  if (!first_slope) return std::nullopt;
  double c = *first_slope;
  // Phase: h - c theta, of period 2 pi |c|, is the same for every point of a helix.
  std::vector<double> phase(k);
  for (std::size_t q = 0; q < k; ++q) phase[q] = cyl.h[q] - c * cyl.theta[q];
  double h0 = circularMean(phase, std::abs(kTwoPi * c));
  HelixOrdering out;
  std::vector<double> unrolled;
  out.max_phase = unroll(cyl, c, h0, unrolled);
  // Slope and offset refined by least squares on the unrolled angles (the steps' median slope carries its
  // noise over every turn), then the turns once more.
  double refined = 0.0, offset = 0.0;
  if (lineFit(unrolled, cyl.h, refined, offset) && std::abs(refined - c) < 0.1 * std::abs(c)) {
    c = refined;
    h0 = offset;
    out.max_phase = unroll(cyl, c, h0, unrolled);
  }
  out.pitch = kTwoPi * c;
  if (out.max_phase > config.max_phase_fraction * std::abs(out.pitch)) return std::nullopt;
  std::vector<std::size_t> by(k);
  std::iota(by.begin(), by.end(), std::size_t{0});
  std::sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) {
    return unrolled[a] < unrolled[b] || (unrolled[a] == unrolled[b] && order[a] < order[b]);
  });
  out.turns = (unrolled[by.back()] - unrolled[by.front()]) / kTwoPi;
  if (out.turns < config.min_turns) return std::nullopt;
  out.order.resize(k);
  for (std::size_t q = 0; q < k; ++q) out.order[q] = order[by[q]];
  return out;
}

}  // namespace spacecurve::curves
