#include <cmath>

#include <gtest/gtest.h>

#include "spacecurve/curves/spike_filter.h"

namespace spacecurve::curves {
namespace {

// Targets about 2 apart on a circle of radius 40 in the xy plane: 60 on an open arc (0.05 rad apart), 120
// around the closed circle; the path turns by 3 degrees at each.
Points3 arc(bool closed) {
  Points3 out;
  const int n = closed ? 120 : 60;
  for (int i = 0; i < n; ++i) {
    const double a = (closed ? 2 * M_PI / n : 0.05) * i;
    out.emplace_back(40 * std::cos(a), 40 * std::sin(a), 0.0);
  }
  return out;
}

// Target i moved off the curve by `height`, perpendicular to it (radially out and up in z).
void pushOff(Points3& points, std::size_t i, double height) {
  const Eigen::Vector3d radial(points[i].x() / 40.0, points[i].y() / 40.0, 0.0);
  points[i] += height * (0.6 * radial + 0.8 * Eigen::Vector3d::UnitZ());
}

TEST(SpikeFilter, SmoothCurveHasNone) {
  EXPECT_TRUE(findSpikes(arc(false), false).empty());
  EXPECT_TRUE(findSpikes(arc(true), true).empty());
  EXPECT_TRUE(findSpikes({}, false).empty());
  EXPECT_TRUE(findSpikes({{0, 0, 0}, {1, 0, 0}}, false).empty());
}

TEST(SpikeFilter, TargetPushedOffASmoothCurveIsFound) {
  // Steps of 2: a target 10 off the chord of its neighbours turns the path back by 180 - 2 atan(2 / 10) =
  // 157 degrees (over 150) and stands farther off than that chord (4) is long.
  for (const bool closed : {false, true}) {
    Points3 points = arc(closed);
    pushOff(points, 23, 10.0);
    EXPECT_EQ(findSpikes(points, closed), (std::vector<std::size_t>{23})) << closed;
    SpikeConfig high;
    high.min_height = 12.0;  // the spike is lower than this: kept
    EXPECT_TRUE(findSpikes(points, closed, high).empty()) << closed;
    high.min_height = 8.0;
    EXPECT_EQ(findSpikes(points, closed, high), (std::vector<std::size_t>{23})) << closed;
  }
  // Two spikes apart from each other are both found.
  Points3 points = arc(false);
  pushOff(points, 10, 10.0);
  pushOff(points, 40, 9.0);  // turns by 180 - 2 atan(2 / 9) = 155 degrees
  EXPECT_EQ(findSpikes(points, false), (std::vector<std::size_t>{10, 40}));
}

TEST(SpikeFilter, BothTheTurnAndTheHeightOverTheChordDecide) {
  // 3.5 off the chord of its neighbours (4 long): the path turns by 180 - 2 atan(2 / 3.5) = 120.5 degrees.
  Points3 points = arc(false);
  pushOff(points, 23, 3.5);
  EXPECT_TRUE(findSpikes(points, false).empty());  // under 150 degrees
  SpikeConfig lenient;
  lenient.min_turn_deg = 115.0;
  EXPECT_TRUE(findSpikes(points, false, lenient).empty());  // turns enough, but lower than the chord is long
  pushOff(points, 23, 1.5);  // 5 off: turns by 136 degrees, higher than the chord is long
  EXPECT_EQ(findSpikes(points, false, lenient), (std::vector<std::size_t>{23}));
  EXPECT_TRUE(findSpikes(points, false).empty());  // still under 150 degrees
}

TEST(SpikeFilter, HairpinTurnWithItsNeighboursFarApartIsNoSpike) {
  // A hairpin: out along y = 0 in steps of 10 to the turning target at x = 10, back along y = 1 in steps
  // of 3. At the turn the path turns back by 180 - atan(1 / 3) = 161.6 degrees, but the turning target
  // stands sqrt(10) = 3.2 from the chord of its neighbours (0, 0) and (7, 1), which is 7.1 long: a real
  // doubling back of the curve, not a target off it.
  Points3 points;
  for (int x = -30; x <= 10; x += 10) points.emplace_back(x, 0.0, 0.0);
  for (int k = 1; k <= 12; ++k) points.emplace_back(10.0 - 3.0 * k, 1.0, 0.0);
  EXPECT_TRUE(findSpikes(points, false).empty());
  // The same target pushed out along x by 20 is a spike: 23 from the chord's end, the chord 7.1 long.
  points[4].x() += 20.0;
  EXPECT_EQ(findSpikes(points, false), (std::vector<std::size_t>{4}));
}

TEST(SpikeFilter, AnOpenCurvesEndPushedOffItsLineIsOneAsIsAClosedOnesFirst) {
  // An open curve's end pushed 10 off, at right angles: it leaves the line of the next two targets by
  // about 80 degrees (over 60) and stands about 10 off it, more than their spacing (2). An outlier the
  // surface fit could not see; an end that runs on along the curve, however far, stays.
  for (const std::size_t end : {std::size_t{0}, std::size_t{59}}) {
    Points3 points = arc(false);
    pushOff(points, end, 10.0);
    EXPECT_EQ(findSpikes(points, false), (std::vector<std::size_t>{end})) << end;
    Points3 along = arc(false);
    const Eigen::Vector3d out =
        end == 0 ? Eigen::Vector3d(0, -1, 0) : Eigen::Vector3d(-std::sin(0.05 * 59), std::cos(0.05 * 59), 0);
    along[end] += 10.0 * out;  // a long last step along the tangent
    EXPECT_TRUE(findSpikes(along, false).empty()) << end;
    Points3 near = arc(false);
    pushOff(near, end, 1.5);  // off by less than the spacing: noise at an end
    EXPECT_TRUE(findSpikes(near, false).empty()) << end;
    SpikeConfig never;
    never.min_end_turn_deg = 180.0;
    EXPECT_TRUE(findSpikes(points, false, never).empty()) << end;
  }
  Points3 loop = arc(true);
  pushOff(loop, 0, 10.0);
  EXPECT_EQ(findSpikes(loop, true), (std::vector<std::size_t>{0}));
  Points3 loop_end = arc(true);
  pushOff(loop_end, 119, 10.0);
  EXPECT_EQ(findSpikes(loop_end, true), (std::vector<std::size_t>{119}));
}

// A zigzag of two spikes in a row: in the (along, up) plane, a = (0, 0), p = (2.09, 12), q = (4.18, -10),
// b = (6.27, 4) (steps of 2.09 along the curve). p turns the path back by 165 degrees and stands 12.2 from
// a (its chord with q clamps there), more than that chord (10.8) is long; q turns it back by 166 degrees
// and stands 14.2 from b, its chord with p 9.0 long. Both are spikes, q the higher.
void zigzag(Points3& points, std::size_t p, std::size_t q, std::size_t b) {
  points[p].z() += 12.0;
  points[q].z() -= 10.0;
  points[b].z() += 4.0;
}

TEST(SpikeFilter, OfTwoSpikesInARowOnlyTheHigherIsReported) {
  Points3 open = arc(true);  // the circle's targets, 2.09 apart, as an open curve
  zigzag(open, 40, 41, 42);
  EXPECT_EQ(findSpikes(open, false), (std::vector<std::size_t>{41}));
  Points3 reversed = arc(true);
  zigzag(reversed, 42, 41, 40);
  EXPECT_EQ(findSpikes(reversed, false), (std::vector<std::size_t>{41}));
  // The same across the closing step of a closed curve: neighbours there are 0 and 119.
  for (const bool higher_last : {false, true}) {
    Points3 loop = arc(true);
    if (higher_last)
      zigzag(loop, 0, 119, 118);
    else
      zigzag(loop, 119, 0, 1);
    EXPECT_EQ(findSpikes(loop, true),
              (std::vector<std::size_t>{higher_last ? std::size_t{119} : std::size_t{0}}))
        << higher_last;
  }
}

}  // namespace
}  // namespace spacecurve::curves
