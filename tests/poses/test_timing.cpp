// The times against the analytic profile written the other way round: distance as a function of time,
// D(t) = A t^2 / 2 on the ramp, and so on, with the finite-difference speeds and accelerations checked.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/poses/timing.h"

namespace spacecurve::poses {
namespace {

std::vector<double> jitteredArcLengths(double start, double length, double step, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.2, 1.8);
  std::vector<double> s{start};
  while (s.back() < start + length - 2 * step) s.push_back(s.back() + step * jitter(rng));
  s.push_back(start + length);
  return s;
}

// Trapezoid with acceleration a, top speed vp reached after ta, total time T, length L.
double distanceAtTime(double t, double a, double vp, double total, double length) {
  const double ta = vp / a;
  if (t <= ta) return 0.5 * a * t * t;
  if (t <= total - ta) return 0.5 * vp * ta + vp * (t - ta);
  return length - 0.5 * a * (total - t) * (total - t);
}

void expectProfile(const std::vector<double>& s, const TimingResult& r, double a, double vp) {
  const double length = s.back() - s.front();
  const double total = length / vp + vp / a;  // both cases: trapezoid (vp = V) and triangle (vp = sqrt(a L))
  EXPECT_NEAR(r.duration, total, 1e-12 * total);
  EXPECT_NEAR(r.peak_speed, vp, 1e-12 * vp);
  ASSERT_EQ(r.t.size(), s.size());
  EXPECT_EQ(r.t.front(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_NEAR(distanceAtTime(r.t[i], a, vp, total, length), s[i] - s.front(), 1e-9 * length) << i;
  // Finite differences: the mean speed of an interval never exceeds the peak; the change of mean speed
  // between neighbouring intervals (over the change of their mid times) never exceeds a.
  std::vector<double> v, tm;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    v.push_back((s[i + 1] - s[i]) / (r.t[i + 1] - r.t[i]));
    tm.push_back(0.5 * (r.t[i] + r.t[i + 1]));
    EXPECT_LE(v.back(), vp * (1 + 1e-9));
  }
  double largest = 0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const double accel = (v[i + 1] - v[i]) / (tm[i + 1] - tm[i]);
    EXPECT_LE(std::abs(accel), a * (1 + 1e-6)) << i;
    largest = std::max(largest, std::abs(accel));
  }
  EXPECT_NEAR(largest, a, 1e-6 * a);  // on the ramps the mean speeds rise at exactly a
}

TEST(Timing, ConstantSpeedGivesTheSpeedBetweenEveryPair) {
  const std::vector<double> s = jitteredArcLengths(-20, 480, 0.8, 1);  // from an approach pose at s = -20
  const TimingResult r = timeAlongArcLength(s, {50.0, 0.0});
  ASSERT_EQ(r.t.size(), s.size());
  EXPECT_EQ(r.t.front(), 0.0);
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    EXPECT_NEAR((s[i + 1] - s[i]) / (r.t[i + 1] - r.t[i]), 50.0, 50.0 * 1e-9) << i;
  EXPECT_NEAR(r.duration, 480.0 / 50.0, 1e-12);
  EXPECT_FALSE(r.triangular);
}

TEST(Timing, TrapezoidRampsAtTheAccelerationAndCruisesAtTheSpeed) {
  const std::vector<double> s = jitteredArcLengths(0, 300, 0.05, 2);
  const double v = 50, a = 400;
  const TimingResult r = timeAlongArcLength(s, {v, a});
  EXPECT_FALSE(r.triangular);
  EXPECT_NEAR(r.ramp_length, v * v / (2 * a), 1e-12);
  expectProfile(s, r, a, v);
  // Between the ramps the speed is the requested one, to 1e-9.
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i] > r.ramp_length && s[i + 1] < 300 - r.ramp_length) {
      EXPECT_NEAR((s[i + 1] - s[i]) / (r.t[i + 1] - r.t[i]), v, v * 1e-9) << i;
    }
}

TEST(Timing, ShortPathsGetATriangularProfile) {
  const std::vector<double> s = jitteredArcLengths(5, 2, 0.002, 3);
  const double v = 50, a = 400;  // the ramps would need 6.25 > 2
  const TimingResult r = timeAlongArcLength(s, {v, a});
  EXPECT_TRUE(r.triangular);
  expectProfile(s, r, a, std::sqrt(a * 2.0));
}

TEST(Timing, TimesAToolPathAndRejectsBadInput) {
  ToolPath path;
  for (const double s : {-10.0, 0.0, 2.0, 2.0, 7.0}) {
    Pose pose;
    pose.s = s;
    path.poses.push_back(pose);
    path.kinds.push_back(MoveKind::kPath);
  }
  const ToolPath timed = timePath(path, {4.0, 0.0});
  EXPECT_EQ(timed.t, (std::vector<double>{0.0, 2.5, 3.0, 3.0, 4.25}));
  EXPECT_THROW(timeAlongArcLength({0, 1}, {0.0, 0.0}), ConfigError);
  EXPECT_THROW(timeAlongArcLength({0, 1}, {-3.0, 0.0}), ConfigError);
  EXPECT_THROW(timeAlongArcLength({0, 1}, {std::nan(""), 0.0}), ConfigError);
  EXPECT_THROW(timeAlongArcLength({0, 1}, {1.0, -1.0}), ConfigError);
  EXPECT_THROW(timeAlongArcLength({0, 2, 1}, {1.0, 0.0}), DataError);
  EXPECT_TRUE(timeAlongArcLength({}, {1.0, 1.0}).t.empty());
  EXPECT_EQ(timeAlongArcLength({3.0}, {1.0, 1.0}).t, std::vector<double>{0.0});
}

}  // namespace
}  // namespace spacecurve::poses
