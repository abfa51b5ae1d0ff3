#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "spacecurve/curves/gap_evidence.h"
#include "support/layout_random.h"

namespace spacecurve::curves {
namespace {

// GapSums with mean m and exactly the variance of an exponential (m^2): the gamma model's shape is 1.
GapSums exponentialLike(std::size_t count, double mean) {
  const double n = static_cast<double>(count);
  return {count, n * mean, 2.0 * n * mean * mean};
}

TEST(GapEvidence, ShapeOfConstantGapsIsLargeAndOfRandomGapsNearOne) {
  GapSums even;
  for (int i = 0; i < 50; ++i) even.add(2.5);
  EXPECT_DOUBLE_EQ(even.mean(), 2.5);
  EXPECT_GE(even.shape(), 100.0);  // no variance: as even as the model goes (clamped)

  // 10^5 exponential gaps (-ln U, mean 1) and 10^5 gamma(4) gaps (sums of 4 exponentials). By the delta
  // method the shape estimate m^2 / v of gamma(k) samples has relative standard deviation
  // sqrt((2 + 2 / k) / n): 0.63 % for k = 1, 0.5 % for k = 4; 3 % is five of them or more.
  test::LayoutRandom rng(14);
  GapSums exponential, gamma4;
  for (int i = 0; i < 100000; ++i) {
    exponential.add(-std::log(1.0 - rng.uniform()));
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) sum += -std::log(1.0 - rng.uniform());
    gamma4.add(sum);
  }
  EXPECT_NEAR(exponential.mean(), 1.0, 0.02);
  EXPECT_NEAR(exponential.shape(), 1.0, 0.03);
  EXPECT_NEAR(gamma4.mean(), 4.0, 0.05);
  EXPECT_NEAR(gamma4.shape(), 4.0, 0.12);

  // Sums of two halves are the sums of the whole.
  GapSums a, b, whole;
  for (int i = 0; i < 10; ++i) {
    (i % 2 ? a : b).add(i + 0.5);
    whole.add(i + 0.5);
  }
  const GapSums both = a + b;
  EXPECT_EQ(both.count, whole.count);
  EXPECT_DOUBLE_EQ(both.sum, whole.sum);
  EXPECT_DOUBLE_EQ(both.sum_squares, whole.sum_squares);
  EXPECT_EQ(GapSums{}.mean(), 0.0);
}

TEST(GapEvidence, OutlierLengthForShapeOneIsTheExponentialQuantile) {
  // Largest of n exponential gaps of mean m exceeds x with probability 1 - (1 - e^{-x/m})^n ~ n e^{-x/m}:
  // the limit at alpha is m ln(n / alpha).
  for (const std::size_t n : {6u, 40u, 150u, 2000u})
    for (const double alpha : {0.002, 0.01, 0.1}) {
      const GapSums sums = exponentialLike(n, 3.0);
      ASSERT_NEAR(sums.shape(), 1.0, 1e-12);
      const double expected = 3.0 * std::log(static_cast<double>(n) / alpha);
      EXPECT_NEAR(outlierGapLength(sums, alpha), expected, 1e-6 * expected) << n << " " << alpha;
      const double among = 3.0 * std::log(5.0 * static_cast<double>(n) / alpha);
      EXPECT_NEAR(outlierGapLength(sums, alpha, 5 * n), among, 1e-6 * among) << n << " " << alpha;
    }
}

TEST(GapEvidence, OutlierLengthForShapeTwoSolvesTheGammaTail) {
  // Gamma(2, scale m / 2): P(X > x) = e^{-y} (1 + y), y = 2 x / m. The limit L solves n P(X > L) = alpha.
  const double m = 1.5;
  const std::size_t n = 80;
  const GapSums sums{n, n * m, n * (m * m + m * m / 2.0)};  // variance m^2 / 2: shape 2
  ASSERT_NEAR(sums.shape(), 2.0, 1e-12);
  const double alpha = 0.002;
  const double y = 2.0 * outlierGapLength(sums, alpha) / m;
  EXPECT_NEAR(static_cast<double>(n) * std::exp(-y) * (1.0 + y), alpha, 1e-6 * alpha);
}

TEST(GapEvidence, OutlierLengthFallsWithAlphaAndGrowsWithTheCount) {
  const GapSums sums = exponentialLike(60, 1.0);
  double previous = 1e300;
  for (const double alpha : {1e-6, 1e-4, 1e-3, 0.002, 0.01, 0.05, 0.2}) {
    const double limit = outlierGapLength(sums, alpha);
    EXPECT_LT(limit, previous) << alpha;
    previous = limit;
  }
  previous = 0.0;
  for (const std::size_t among : {2u, 10u, 60u, 100u, 1000u, 100000u}) {
    const double limit = outlierGapLength(sums, 0.002, among);
    EXPECT_GT(limit, previous) << among;
    previous = limit;
  }
  // The same holds for an even (large shape) and a clumped distribution.
  GapSums even;
  for (int i = 0; i < 60; ++i) even.add(1.0 + 0.01 * (i % 3));
  EXPECT_LT(outlierGapLength(even, 0.01), outlierGapLength(even, 0.001));
  EXPECT_LT(outlierGapLength(even, 0.002, 10), outlierGapLength(even, 0.002, 1000));
  EXPECT_EQ(outlierGapLength(GapSums{}, 0.002), 0.0);
}

TEST(GapEvidence, EndDirectionOfAStraightEndIsExactAndNoneInsideOrInABlob) {
  const Eigen::Vector3d end(1.0, 2.0, 3.0), along = Eigen::Vector3d(2.0, -1.0, 2.0) / 3.0;  // unit
  Points3 behind;
  for (int k = 1; k <= 5; ++k) behind.push_back(end - 1.5 * k * along);
  const auto d = endDirection(end, behind);
  ASSERT_TRUE(d.has_value());
  EXPECT_LT((*d - along).norm(), 1e-12);  // leaves forward, away from the points behind it
  // The end itself among the near points changes nothing.
  Points3 with_end = behind;
  with_end.push_back(end);
  ASSERT_TRUE(endDirection(end, with_end).has_value());
  EXPECT_LT((*endDirection(end, with_end) - along).norm(), 1e-12);

  Points3 both_sides;  // an interior point: neighbours ahead and behind
  for (int k = 1; k <= 4; ++k) {
    both_sides.push_back(end - k * along);
    both_sides.push_back(end + k * along);
  }
  EXPECT_FALSE(endDirection(end, both_sides).has_value());

  Points3 blob;  // a 3 x 3 x 3 cube of points spaced 1 next to the end: no direction
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) blob.push_back(end + Eigen::Vector3d(2.0 + i, j, k));
  EXPECT_FALSE(endDirection(end, blob).has_value());
  EXPECT_FALSE(endDirection(end, {}).has_value());
  EXPECT_FALSE(endDirection(end, {end}).has_value());  // no distinct point
}

TEST(GapEvidence, ContinuationAngleOfCollinearEndsIsZeroAndOfARightAngleNinety) {
  const Eigen::Vector3d a(0, 0, 0), b(5, 0, 0);
  // a's curve leaves it towards +x (towards b), b's leaves it towards -x (towards a): one straight curve.
  EXPECT_NEAR(continuationAngleDeg(a, Eigen::Vector3d::UnitX(), b, -Eigen::Vector3d::UnitX()), 0.0, 1e-9);
  // a leaves along +y: the gap turns it by 90 degrees; b still continues.
  EXPECT_NEAR(continuationAngleDeg(a, Eigen::Vector3d::UnitY(), b, -Eigen::Vector3d::UnitX()), 90.0, 1e-9);
  EXPECT_NEAR(continuationAngleDeg(a, Eigen::Vector3d::UnitX(), b, Eigen::Vector3d::UnitZ()), 90.0, 1e-9);
  // Both ends leave away from each other: turning back.
  EXPECT_NEAR(continuationAngleDeg(a, -Eigen::Vector3d::UnitX(), b, Eigen::Vector3d::UnitX()), 180.0, 1e-9);
  // 30 degrees at one end.
  const Eigen::Vector3d tilted(std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0);
  EXPECT_NEAR(continuationAngleDeg(a, tilted, b, -Eigen::Vector3d::UnitX()), 30.0, 1e-9);
  EXPECT_EQ(continuationAngleDeg(a, std::nullopt, b, -Eigen::Vector3d::UnitX()), 180.0);
}

// The ordered open path of a circle (radius r, centre 0, in the xy plane) at the given angles, ascending:
// its gaps, largest gap and the ends' exact directions (the first end leaves backwards along the circle).
struct CirclePath {
  Eigen::Vector3d first, last;
  Eigen::Vector3d leave_first, leave_last;
  GapSums sums;
  double largest = 0.0;
};

CirclePath circlePath(double r, const std::vector<double>& angles) {
  const auto at = [&](double a) { return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0); };
  const auto tangent = [](double a) { return Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0); };
  CirclePath p;
  p.first = at(angles.front());
  p.last = at(angles.back());
  p.leave_first = -tangent(angles.front());
  p.leave_last = tangent(angles.back());
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const double gap = (at(angles[i]) - at(angles[i - 1])).norm();
    p.sums.add(gap);
    p.largest = std::max(p.largest, gap);
  }
  return p;
}

TEST(GapEvidence, EvenCircleWithOneGapOfOneAndAHalfSpacingsCloses) {
  // 40 targets: 39 steps of s and the closing gap of 1.5 s (2 pi = 40.5 s).
  const double s = 2 * M_PI / 40.5;
  std::vector<double> angles;
  for (int i = 0; i < 40; ++i) angles.push_back(i * s);
  const CirclePath p = circlePath(30.0, angles);
  const ClosureEvidence e = closureEvidence(p.first, p.leave_first, p.last, p.leave_last, p.sums, p.largest);
  EXPECT_TRUE(e.closed) << e.reason;
  EXPECT_FALSE(e.weak) << e.reason;
  EXPECT_NEAR(e.closing_gap, 2 * 30.0 * std::sin(0.75 * s), 1e-9);
  EXPECT_NEAR(e.largest_internal, 2 * 30.0 * std::sin(0.5 * s), 1e-9);
  // The chord of the closing gap turns each end by half the angle it spans.
  EXPECT_NEAR(e.continuation_deg, 0.75 * s * 180 / M_PI, 1e-6);
  EXPECT_EQ(e.reason.rfind("closed", 0), 0u) << e.reason;
}

TEST(GapEvidence, EvenArcOfTwoHundredSeventyDegreesStaysOpenNamingTheLimit) {
  std::vector<double> angles;
  for (int i = 0; i < 40; ++i) angles.push_back(1.5 * M_PI * i / 39.0);
  const CirclePath p = circlePath(30.0, angles);
  const ClosureEvidence e = closureEvidence(p.first, p.leave_first, p.last, p.leave_last, p.sums, p.largest);
  EXPECT_FALSE(e.closed);
  EXPECT_NEAR(e.closing_gap, 30.0 * std::sqrt(2.0), 1e-9);  // the chord of the missing 90 degrees
  EXPECT_GT(e.closing_gap, e.outlier_gap);
  EXPECT_EQ(e.reason.rfind("open", 0), 0u) << e.reason;
  EXPECT_NE(e.reason.find("exceeds"), std::string::npos) << e.reason;
  EXPECT_NE(e.reason.find("outlier limit"), std::string::npos) << e.reason;
}

TEST(GapEvidence, ClosingSegmentThatTurnsTheEndsBackStaysOpen) {
  // A hairpin: two legs 1 apart joined at x = 20, their free ends at x = 0 flaring away from each other
  // (each leaves at 26.6 degrees off -x): the closing gap of 1 is as small as any step, but closing it
  // would turn the ends by 90 + 26.6 degrees.
  GapSums sums;
  for (int i = 0; i < 41; ++i) sums.add(1.0);
  const Eigen::Vector3d first(0, 0, 0), last(0, 1, 0);
  const Eigen::Vector3d leave_first = Eigen::Vector3d(-1, -0.5, 0).normalized();
  const Eigen::Vector3d leave_last = Eigen::Vector3d(-1, 0.5, 0).normalized();
  const ClosureEvidence e = closureEvidence(first, leave_first, last, leave_last, sums, 1.0);
  EXPECT_FALSE(e.closed);
  EXPECT_NEAR(e.continuation_deg, 90.0 + std::atan(0.5) * 180 / M_PI, 1e-9);
  EXPECT_NE(e.reason.find("turn the ends"), std::string::npos) << e.reason;
  // The same ends leaving towards each other (a loop's ends) close.
  const ClosureEvidence loop =
      closureEvidence(first, Eigen::Vector3d(0, 1, 0), last, Eigen::Vector3d(0, -1, 0), sums, 1.0);
  EXPECT_TRUE(loop.closed) << loop.reason;
  EXPECT_NEAR(loop.continuation_deg, 0.0, 1e-9);
}

TEST(GapEvidence, OneEndLaggingPastNinetyDegreesClosesWhereTheOtherContinuesWell) {
  // A sparse loop: the closing chord from last (0, 1) to first (0, 0) along -y; the last end leaves along -y
  // turned 30 degrees (continues well), the first end's direction lags 95 degrees past the chord. The
  // larger angle is over 90 but within 100 and the two average 62.5: closed. Ends a hairpin's way (both
  // just past 90: 92 and 92, or 95 and 95) stay open; so does a first end at 105.
  GapSums sums;
  for (int i = 0; i < 41; ++i) sums.add(1.0);
  const Eigen::Vector3d first(0, 0, 0), last(0, 1, 0);
  const auto at = [](double deg_from_minus_y, double side) {  // a unit direction deg away from -y
    const double a = deg_from_minus_y * M_PI / 180.0;
    return Eigen::Vector3d(side * std::sin(a), -std::cos(a), 0.0);
  };
  const auto closes = [&](double last_deg, double first_deg) {  // first's angle is from +y (towards last)
    const Eigen::Vector3d leave_last = at(last_deg, 1.0), leave_first = -at(first_deg, 1.0);
    return closureEvidence(first, leave_first, last, leave_last, sums, 1.0);
  };
  const ClosureEvidence lagging = closes(30.0, 95.0);
  EXPECT_TRUE(lagging.closed) << lagging.reason;
  EXPECT_NEAR(lagging.continuation_deg, 95.0, 1e-9);
  EXPECT_FALSE(closes(92.0, 92.0).closed);
  EXPECT_FALSE(closes(95.0, 95.0).closed);
  EXPECT_FALSE(closes(30.0, 105.0).closed);
  GapEvidenceConfig strict;
  strict.lenient_continuation_deg = 90.0;
  EXPECT_FALSE(closureEvidence(first, -at(95.0, 1.0), last, at(30.0, 1.0), sums, 1.0, strict).closed);
}

TEST(GapEvidence, TooFewGapsNeverClose) {
  GapSums one;
  one.add(1.0);
  const ClosureEvidence e =
      closureEvidence({0, 0, 0}, Eigen::Vector3d(0, 1, 0), {0.1, 0, 0}, Eigen::Vector3d(0, -1, 0), one, 1.0);
  EXPECT_FALSE(e.closed);
  EXPECT_NE(e.reason.find("too few"), std::string::npos) << e.reason;
}

}  // namespace
}  // namespace spacecurve::curves

namespace spacecurve::curves {
namespace {

// A closing gap a little past the outlier limit closes only where the closing segment continues both ends
// smoothly: ends leaving straight towards each other (0 degrees) close at 1.2 times the limit, ends turned
// 60 degrees away from the gap do not, and 1.4 times the limit stays open however smooth.
TEST(GapEvidence, ASmoothContinuationLetsTheClosingGapPassTheLimitALittle) {
  GapSums sums;
  for (int i = 0; i < 60; ++i) sums.add(1.0 + 0.5 * std::sin(i));
  const GapEvidenceConfig config;
  const double limit =
      std::max(outlierGapLength(sums, config.alpha, sums.count + 1), config.largest_ratio * 1.5);
  const auto closing = [&](double ratio, double turn_deg) {
    const Eigen::Vector3d first(0, 0, 0), last(ratio * limit, 0, 0);
    const double t = turn_deg * M_PI / 180.0;
    // the directions the path leaves its ends in: across the gap (first towards last), each turned by t
    const Eigen::Vector3d end_first(std::cos(t), std::sin(t), 0), end_last(-std::cos(t), std::sin(t), 0);
    return closureEvidence(first, end_first, last, end_last, sums, 1.5, config);
  };
  EXPECT_TRUE(closing(0.9, 70.0).closed) << closing(0.9, 70.0).reason;
  EXPECT_TRUE(closing(1.2, 0.0).closed) << closing(1.2, 0.0).reason;
  EXPECT_TRUE(closing(1.2, 45.0).closed) << closing(1.2, 45.0).reason;
  EXPECT_FALSE(closing(1.2, 60.0).closed) << closing(1.2, 60.0).reason;
  EXPECT_FALSE(closing(1.4, 0.0).closed) << closing(1.4, 0.0).reason;
  EXPECT_NE(closing(1.2, 0.0).reason.find("within 1.3 times"), std::string::npos) << closing(1.2, 0.0).reason;
}

}  // namespace
}  // namespace spacecurve::curves
