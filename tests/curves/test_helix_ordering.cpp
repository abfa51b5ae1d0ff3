#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "spacecurve/curves/curve_ordering.h"
#include "spacecurve/curves/helix_ordering.h"

namespace spacecurve::curves {
namespace {

// A helix about a tilted, offset axis: radius 50, pitch 60 per turn, 2.5 turns; targets at uniformly random
// angles, one stretch of 130 degrees left empty (a gap of about 118 along the curve, longer than the 60
// between turns), noise 0.05. The truth is each target's angle.
struct Layout {
  Axis axis;
  Points3 points;
  std::vector<double> angle;
};

Layout helixWithGap(unsigned seed, double pitch) {
  std::mt19937 rng(seed);
  Layout l;
  l.axis.point = Eigen::Vector3d(12.0, -7.0, 30.0);
  l.axis.direction = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const Eigen::Vector3d e1 = l.axis.direction.unitOrthogonal(), e2 = l.axis.direction.cross(e1);
  std::uniform_real_distribution<double> at(0.0, 2.5 * 2 * M_PI);
  std::normal_distribution<double> noise(0.0, 0.05);
  while (l.points.size() < 120) {
    const double t = at(rng);
    if (t > 6.0 && t < 6.0 + 130.0 * M_PI / 180.0) continue;  // the gap
    l.angle.push_back(t);
    l.points.push_back(l.axis.point + 50.0 * (std::cos(t) * e1 + std::sin(t) * e2) +
                       pitch * t / (2 * M_PI) * l.axis.direction +
                       Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return l;
}

// Whether `order` goes along the helix: no step back by more than 3 noise sigmas along it (two targets that
// close may come either way round).
bool advances(const Layout& l, const std::vector<std::size_t>& order) {
  if (order.size() != l.points.size()) return false;
  for (std::size_t q = 1; q < order.size(); ++q)
    if (l.angle[order[q]] < l.angle[order[q - 1]] - 0.15 / 50.0) return false;
  return true;
}

std::vector<std::size_t> byTrueAngle(const Layout& l) {
  std::vector<std::size_t> order(l.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return l.angle[a] < l.angle[b]; });
  return order;
}

TEST(HelixOrdering, AGapLongerThanTheTurnsSpacingIsCrossedAlongTheHelix) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Layout l = helixWithGap(seed, 60.0);
    // A first order with its errors: the true one with the gap bridged across to the next turn (the stretch
    // after the gap visited backwards) and two neighbours swapped.
    std::vector<std::size_t> first = byTrueAngle(l);
    const auto gap =
        std::find_if(first.begin(), first.end(), [&](std::size_t i) { return l.angle[i] > 6.0; });
    std::reverse(gap, gap + 20);
    std::swap(first[40], first[41]);
    const auto helix = orderAsHelix(l.points, l.axis, first);
    ASSERT_TRUE(helix.has_value()) << seed;
    EXPECT_TRUE(advances(l, helix->order)) << seed;
    EXPECT_NEAR(helix->pitch, 60.0, 0.1) << seed;
    EXPECT_NEAR(helix->turns, 2.5, 0.1) << seed;
    EXPECT_LT(helix->max_phase, 0.3) << seed;  // 0.05 noise, over 5 sigmas
  }
}

TEST(HelixOrdering, TheOppositeHandTravelsCounterClockwiseToo) {
  const Layout l = helixWithGap(3, -60.0);
  std::vector<std::size_t> first = byTrueAngle(l);
  std::reverse(first.begin() + 30, first.begin() + 50);  // a stretch the wrong way round
  const auto helix = orderAsHelix(l.points, l.axis, first);
  ASSERT_TRUE(helix.has_value());
  EXPECT_TRUE(advances(l, helix->order));
  EXPECT_NEAR(helix->pitch, -60.0, 0.1);
}

TEST(HelixOrdering, NoHelixNoOrder) {
  // A closed wave about the axis (one turn, the axial position a wave): no pitch, no helix.
  Layout wave;
  std::vector<std::size_t> order;
  for (int i = 0; i < 100; ++i) {
    const double t = 2 * M_PI * i / 100.0;
    wave.points.emplace_back(40 * std::cos(t), 40 * std::sin(t), 8 * std::sin(3 * t));
    order.push_back(static_cast<std::size_t>(i));
  }
  EXPECT_FALSE(orderAsHelix(wave.points, wave.axis, order).has_value());
  // Under one turn of a helix: nothing to untangle.
  Layout part = helixWithGap(2, 60.0);
  Points3 short_part;
  std::vector<std::size_t> kept;
  for (std::size_t q : byTrueAngle(part))
    if (part.angle[q] < 5.0) {
      kept.push_back(short_part.size());
      short_part.push_back(part.points[q]);
    }
  EXPECT_FALSE(orderAsHelix(short_part, part.axis, kept).has_value());
  // A helix with an axial wobble of 20 each turn: its points leave the best helix by over a fifth of the
  // pitch (12).
  Layout varying = helixWithGap(4, 60.0);
  for (std::size_t q = 0; q < varying.points.size(); ++q)
    varying.points[q] += 20.0 * std::sin(varying.angle[q]) * varying.axis.direction;
  EXPECT_FALSE(orderAsHelix(varying.points, varying.axis, byTrueAngle(varying)).has_value());
}

TEST(HelixOrdering, TheSpanningTreesOrderIsAFirstOrderItCorrects) {
  // The planner's use: the tree order of the layout (whatever its errors across the gap) in, the helix out.
  {
    const Layout l = helixWithGap(1, 60.0);
    const auto helix = orderAsHelix(l.points, l.axis, orderAlongCurve(l.points).order.order);
    ASSERT_TRUE(helix.has_value());
    EXPECT_TRUE(advances(l, helix->order));
  }
  // orderAlongCurve does it itself when given the axis: open, the helix named, --closed yes kept.
  {
    const Layout l = helixWithGap(1, 60.0);
    CurveOrderingConfig along;
    along.axis = l.axis;
    const CurveOrderingResult r = orderAlongCurve(l.points, along);
    EXPECT_TRUE(advances(l, r.order.order));
    EXPECT_FALSE(r.order.closed);
    EXPECT_NE(r.closure.reason.find("open: a helix of 2."), std::string::npos) << r.closure.reason;
    along.closure = Closure::kClosed;
    EXPECT_TRUE(orderAlongCurve(l.points, along).order.closed);
  }
  // The axis given with a length other than 1: the same order and pitch.
  const Layout l = helixWithGap(2, 60.0);
  Axis scaled = l.axis;
  scaled.direction *= 7.0;
  const auto helix = orderAsHelix(l.points, scaled, byTrueAngle(l));
  ASSERT_TRUE(helix.has_value());
  EXPECT_NEAR(helix->pitch, 60.0, 0.1);
}

}  // namespace
}  // namespace spacecurve::curves
