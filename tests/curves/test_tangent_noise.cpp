// tangentNoise and tangentBias against Monte Carlo truth: the path fitted to many noisy copies of targets on
// an analytic circle, its tangent compared with the circle's.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/curves/path_spline.h"
#include "spacecurve/curves/sampling_adequacy.h"
#include "spacecurve/curves/spline_fitting.h"
#include "spacecurve/curves/tangent_noise.h"
#include "support/layout_random.h"

namespace spacecurve::curves {
namespace {

constexpr double kRadius = 16.0;

Eigen::Vector3d onCircle(double a) { return {kRadius * std::cos(a), kRadius * std::sin(a), 0.0}; }

// The circle's unit tangent (counter-clockwise) at the point of the circle nearest `p`.
Eigen::Vector3d circleTangent(const Eigen::Vector3d& p) {
  const double a = std::atan2(p.y(), p.x());
  return {-std::sin(a), std::cos(a), 0.0};
}

// `n` angles in [0, span), uniformly random (sorted), none closer than 0.2 of the mean spacing: random
// spacing as markers stuck on by hand, close pairs included.
std::vector<double> randomAngles(int n, double span, std::uint64_t seed) {
  test::LayoutRandom rng(seed);
  const double min_gap = 0.2 * span / n;
  std::vector<double> a;
  while (static_cast<int>(a.size()) < n) {
    const double x = rng.uniform(0.0, span);
    if (std::all_of(a.begin(), a.end(), [&](double y) { return std::abs(x - y) > min_gap; })) a.push_back(x);
  }
  std::sort(a.begin(), a.end());
  return a;
}

// Per segment (u = 0, 1/4, ..., 1): the noise of the path's unit tangent over `trials` noisy copies, as
// the standard deviation per direction across the path (its systematic part removed), the largest over u;
// and tangentNoise's prediction, averaged over the trials.
struct Calibration {
  std::vector<double> measured, predicted;
};

Calibration calibrate(const std::vector<double>& angles, bool closed, double sigma, double smoothing,
                      int trials) {
  const std::size_t n = angles.size(), segments = closed ? n : n - 1;
  constexpr int kU = 5;
  std::vector<Eigen::Vector3d> sum(segments * kU, Eigen::Vector3d::Zero());
  std::vector<double> square(segments * kU, 0.0);
  Calibration c;
  c.predicted.assign(segments, 0.0);
  test::LayoutRandom rng(77);
  PathSplineConfig config;
  config.parameterization = Parameterization::kChordLength;
  config.smoothing = smoothing;
  for (int t = 0; t < trials; ++t) {
    Points3 targets;
    for (double a : angles) targets.push_back(onCircle(a) + rng.normal3(sigma));
    const PathSplineResult path = fitPathSpline(targets, closed, sigma, config);
    EXPECT_EQ(path.tangent_noise.size(), segments);
    for (std::size_t j = 0; j < segments && j < path.tangent_noise.size(); ++j) {
      c.predicted[j] += path.tangent_noise[j] / trials;
      for (int k = 0; k < kU; ++k) {
        const double u = k / (kU - 1.0);
        const Eigen::Vector3d d = path.spline.derivative(j, u).normalized();
        const Eigen::Vector3d error = d - circleTangent(path.spline.position(j, u));
        sum[j * kU + k] += error;
        square[j * kU + k] += error.squaredNorm();
      }
    }
  }
  c.measured.assign(segments, 0.0);
  for (std::size_t j = 0; j < segments; ++j)
    for (int k = 0; k < kU; ++k) {
      const Eigen::Vector3d mean = sum[j * kU + k] / trials;
      const double variance = square[j * kU + k] / trials - mean.squaredNorm();
      c.measured[j] = std::max(c.measured[j], std::sqrt(std::max(0.0, variance) / 2.0));
    }
  return c;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The measured noise over the predicted: median within [median_low, median_high], each segment within
// [low, high], or [low, end_high] for the first and last `end_segments` of an open curve.
void expectCalibrated(const Calibration& c, double median_low, double median_high, double low, double high,
                      std::size_t end_segments = 0, double end_high = 0.0) {
  std::vector<double> ratio;
  for (std::size_t j = 0; j < c.measured.size(); ++j) ratio.push_back(c.measured[j] / c.predicted[j]);
  EXPECT_GT(median(ratio), median_low);
  EXPECT_LT(median(ratio), median_high);
  for (std::size_t j = 0; j < ratio.size(); ++j) {
    const bool end = j < end_segments || j + end_segments >= ratio.size();
    EXPECT_GT(ratio[j], low) << "segment " << j << ": measured " << c.measured[j] << ", predicted "
                             << c.predicted[j];
    EXPECT_LT(ratio[j], end ? end_high : high)
        << "segment " << j << ": measured " << c.measured[j] << ", predicted " << c.predicted[j];
  }
}

TEST(TangentNoise, SmoothedTargetsAtRandomSpacingMatchMonteCarlo) {
  // Targets at random angles around a circle of radius 16 (close pairs down to a fifth of the mean
  // spacing), smoothed for their noise: the smoothing couples neighbours, so the tangent's noise is far from
  // sigma sqrt(2) / h. The weight is chosen from each noisy copy, which a fixed weight's prediction leaves
  // out: the path's tangent_noise carries kWeightChoiceNoise for it. Then an open arc.
  // Near an open curve's ends the weight's choice moves the path more: up to 1.46 times the prediction on
  // its first and last 4 segments (the adequacy's tangent_factor, 4.5, covers the rest of the tail).
  struct Case {
    int targets;
    double sigma, span;
    bool closed;
  };
  for (const Case& k :
       {Case{60, 0.14, 2 * M_PI, true}, Case{30, 0.14, 2 * M_PI, true}, Case{60, 0.05, 2 * M_PI, true},
        Case{60, 0.2, 2 * M_PI, true}, Case{150, 0.02, 2 * M_PI, true}, Case{40, 0.1, 2.5, false}}) {
    SCOPED_TRACE(std::to_string(k.targets) + " targets, sigma " + std::to_string(k.sigma) +
                 (k.closed ? ", closed" : ", open"));
    const Calibration c =
        calibrate(randomAngles(k.targets, k.span, 5), k.closed, k.sigma, kAutoSmoothing, 250);
    expectCalibrated(c, 0.9, 1.1, 0.75, 1.35, k.closed ? 0 : 4, 1.55);
  }
}

TEST(TangentNoise, InterpolatedTargetsMatchMonteCarlo) {
  // Smoothing 0: the path interpolates the noisy targets (not-a-knot ends when open); no weight to choose,
  // so the prediction is the noise itself, up to the Monte Carlo's own spread.
  const Calibration open = calibrate(randomAngles(25, 2.0, 9), false, 0.05, 0.0, 400);
  expectCalibrated(open, 0.93, 1.07, 0.8, 1.25);
  const Calibration closed = calibrate(randomAngles(40, 2 * M_PI, 4), true, 0.05, 0.0, 400);
  expectCalibrated(closed, 0.93, 1.07, 0.8, 1.25);
}

}  // namespace
}  // namespace spacecurve::curves

namespace spacecurve::curves {
namespace {

// An ellipse of semi-axes 30 and 8: radius of curvature 2.1 at its ends, 112 at its sides.
constexpr double kA = 30.0, kB = 8.0;
Eigen::Vector3d onEllipse(double t) { return {kA * std::cos(t), kB * std::sin(t), 0.0}; }

// The ellipse's unit tangent at its point nearest `p` (a dense search, then golden section).
Eigen::Vector3d ellipseTangent(const Eigen::Vector3d& p) {
  constexpr int kSamples = 4096;
  int best = 0;
  for (int k = 1; k < kSamples; ++k)
    if ((onEllipse(2 * M_PI * k / kSamples) - p).squaredNorm() <
        (onEllipse(2 * M_PI * best / kSamples) - p).squaredNorm())
      best = k;
  double lo = 2 * M_PI * (best - 1) / kSamples, hi = 2 * M_PI * (best + 1) / kSamples;
  const auto f = [&](double t) { return (onEllipse(t) - p).squaredNorm(); };
  for (int it = 0; it < 60; ++it) {
    const double a = lo + 0.381966 * (hi - lo), b = hi - 0.381966 * (hi - lo);
    (f(a) < f(b) ? hi : lo) = f(a) < f(b) ? b : a;
  }
  const double t = 0.5 * (lo + hi);
  return Eigen::Vector3d(-kA * std::sin(t), kB * std::cos(t), 0.0).normalized();
}

TEST(TangentBias, IsLargestWhereTheSmoothingCutsTheEllipsesEnds) {
  // Noise-free targets smoothed as if their noise were 0.15: the smoothing cuts the tight ends, and the cut
  // changes along the path, which turns its tangent beside the ends too (up to 0.17 rad here). The estimate
  // is the cut smoothed once more: it finds where the turn is, spread wider and 2-8 times below it at the
  // ends.
  const std::vector<double> angles = randomAngles(90, 2 * M_PI, 3);
  Points3 targets;
  for (double a : angles) targets.push_back(onEllipse(a));
  PathSplineConfig config;
  config.parameterization = Parameterization::kChordLength;
  const PathSplineResult path = fitPathSpline(targets, true, 0.15, config);
  ASSERT_EQ(path.tangent_bias.size(), targets.size());
  double worst = 0.0, ends = 0.0, sides = 0.0;
  int at_ends = 0, at_sides = 0;
  for (std::size_t j = 0; j < targets.size(); ++j) {
    double turn = 0.0;
    for (int k = 0; k <= 4; ++k) {
      const Eigen::Vector3d d = path.spline.derivative(j, k / 4.0).normalized();
      const Eigen::Vector3d t = ellipseTangent(path.spline.position(j, k / 4.0));
      turn = std::max(turn, std::atan2(d.cross(t).norm(), d.dot(t)));
    }
    worst = std::max(worst, turn);
    if (turn > 0.05) {
      EXPECT_GT(path.tangent_bias[j], 0.1 * turn) << "segment " << j << " turns " << turn;
    }
    const double x = std::abs(targets[j].x());
    if (x > 0.8 * kA) {
      ends += path.tangent_bias[j];
      ++at_ends;
    } else if (x < 0.5 * kA) {
      sides += path.tangent_bias[j];
      ++at_sides;
    }
  }
  EXPECT_GT(worst, 0.1);
  EXPECT_LT(*std::max_element(path.tangent_bias.begin(), path.tangent_bias.end()), worst);
  ASSERT_GT(at_ends, 0);
  ASSERT_GT(at_sides, 0);
  EXPECT_GT(ends / at_ends, 3.0 * sides / at_sides);
}

TEST(TangentBias, NoOffsetsNoEstimateAndOnePerKnot) {
  const Points3 square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const CubicSpline3 path = interpolateSpline(square, {Parameterization::kChordLength, true});
  EXPECT_TRUE(tangentBias(path, {}, {}).empty());
  EXPECT_THROW(tangentBias(path, {}, Points3(3, Eigen::Vector3d::Zero())), ConfigError);
  const std::vector<double> none = tangentBias(path, {}, Points3(4, Eigen::Vector3d::Zero()));
  ASSERT_EQ(none.size(), 4u);
  for (double b : none) EXPECT_EQ(b, 0.0);
}

}  // namespace
}  // namespace spacecurve::curves

namespace spacecurve::curves {
namespace {

TEST(Smoother, ColumnsOfASymmetricSmootherThatKeepsConstants) {
  // Reinsch's smoother reproduces straight lines, so H 1 = 1: every row, and (H symmetric) every column,
  // sums to 1; H_ik = H_ki. Uneven spans, open and closed.
  const std::vector<double> spans{0.5, 2.0, 1.0, 3.5, 0.3, 1.2, 2.2};
  for (const bool closed : {false, true}) {
    const std::vector<double> h(spans.begin(), spans.end() - (closed ? 0 : 1));
    const Smoother smoother(h, 2.0, closed);
    const std::size_t n = smoother.targets();
    ASSERT_EQ(n, closed ? 7u : 7u);
    std::vector<Points3> columns;
    for (std::size_t i = 0; i < n; ++i) columns.push_back(smoother.column(i));
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        sum += columns[i][k].x();
        EXPECT_NEAR(columns[i][k].x(), columns[k][i].x(), 1e-12) << i << ", " << k;
        EXPECT_EQ(columns[i][k].y(), 0.0);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << (closed ? "closed " : "open ") << i;
      EXPECT_LT(columns[i][i].x(), 1.0);  // the weight > 0 spreads the impulse
    }
    const Points3 impulse = Smoother(h, 0.0, closed).column(2);
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(impulse[k].x(), k == 2 ? 1.0 : 0.0);
    EXPECT_THROW(smoother.column(n), ConfigError);
    // smooth(y) is H y: the columns' sum weighted by y; an open smoother keeps a straight line in its
    // parameter (a closed one constants only); another count of values is refused.
    Points3 y(n);
    double t = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      y[k] = Eigen::Vector3d(closed ? 2.0 : t, 0.5 * std::sin(3.0 * k), -1.0);
      if (k < h.size()) t += h[k];
    }
    const Points3 f = smoother.smooth(y);
    for (std::size_t k = 0; k < n; ++k) {
      double x = 0.0, y_sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        x += columns[i][k].x() * y[i].x();
        y_sum += columns[i][k].x() * y[i].y();
      }
      EXPECT_NEAR(f[k].x(), x, 1e-12) << k;
      EXPECT_NEAR(f[k].y(), y_sum, 1e-12) << k;
      EXPECT_NEAR(f[k].x(), y[k].x(), 1e-10) << k;  // the line (or the constant) kept
      EXPECT_NEAR(f[k].z(), -1.0, 1e-12) << k;
    }
    EXPECT_THROW(smoother.smooth(Points3(n + 1, Eigen::Vector3d::Zero())), ConfigError);
    EXPECT_THROW(Smoother(h, -1.0, closed), ConfigError);
    EXPECT_THROW(Smoother({1.0}, 2.0, closed), ConfigError);  // too few targets to smooth
  }
}

TEST(InterpolateSplineAt, IsInterpolateSplineForItsKnotsAndChecksThem) {
  const Points3 p{{0, 0, 0}, {1, 0.2, 0}, {2.5, 1, 0.3}, {3, 2.5, 0.1}, {2, 4, -0.5}};
  for (const bool closed : {false, true}) {
    for (const Parameterization m : {Parameterization::kCentripetal, Parameterization::kChordLength}) {
      const SplineFittingConfig config{m, closed, EndCondition::kNotAKnot};
      const CubicSpline3 a = interpolateSpline(p, config);
      const CubicSpline3 b = interpolateSplineAt(p, knotParameter(p, m, closed), config);
      ASSERT_EQ(a.segmentCount(), b.segmentCount());
      for (std::size_t j = 0; j < a.segmentCount(); ++j)
        for (double u : {0.0, 0.3, 1.0}) {
          EXPECT_LT((a.position(j, u) - b.position(j, u)).norm(), 1e-12);
          EXPECT_LT((a.derivative(j, u) - b.derivative(j, u)).norm(), 1e-11);
        }
    }
  }
  EXPECT_THROW(interpolateSplineAt(p, {0, 1, 2, 3}, {}), ConfigError);     // one knot short
  EXPECT_THROW(interpolateSplineAt(p, {0, 1, 1, 2, 3}, {}), ConfigError);  // not increasing
}

TEST(TangentNoise, NoEstimateWithoutNoiseOrBeyondTheTargetLimit) {
  Points3 p;
  for (int i = 0; i < 12; ++i) p.push_back(onCircle(0.3 * i));
  const CubicSpline3 path = interpolateSpline(p, {Parameterization::kChordLength, false});
  EXPECT_TRUE(tangentNoise(path, {}, nullptr, 0.0).empty());
  EXPECT_TRUE(tangentNoise(path, {}, nullptr, 0.1, 11).empty());
  EXPECT_EQ(tangentNoise(path, {}, nullptr, 0.1).size(), 11u);
  const Smoother other(std::vector<double>(5, 1.0), 1.0, false);  // 6 targets, not the path's 12
  EXPECT_THROW(tangentNoise(path, {}, &other, 0.1), ConfigError);
}

TEST(SegmentAdequacy, FlagsATangentTheNoiseOrTheCutMayTurnPastTheLimit) {
  // A straight line of 6 targets 1 apart (no position error): the tangent estimate is
  // atan(tangent_factor * noise + bias_factor * bias), flagged above 3 degrees.
  Points3 p;
  for (int i = 0; i < 6; ++i) p.emplace_back(i, 0.0, 0.0);
  const AdequacyConfig config;
  const double limit = std::tan(3.0 * M_PI / 180.0);
  const std::vector<double> noise{0.0, 0.99 * limit / config.tangent_factor,
                                  1.01 * limit / config.tangent_factor, 0.0, 0.0};
  const std::vector<double> bias{0.0, 0.0, 0.0, 1.01 * limit / config.tangent_bias_factor, 0.0};
  const std::vector<SegmentAdequacy> a =
      segmentAdequacy(p, {Parameterization::kChordLength, false}, config, nullptr, nullptr, &noise, &bias);
  ASSERT_EQ(a.size(), 5u);
  const std::vector<bool> expected{false, false, true, true, false};
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_EQ(a[j].tangent_flagged, expected[j]) << j;
    EXPECT_FALSE(a[j].flagged) << j;
    EXPECT_EQ(a[j].adequate(), !expected[j]) << j;
  }
  EXPECT_NEAR(a[1].tangent_deg, 0.99 * 3.0, 0.01);
  const std::vector<double> short_list{0.0, 0.0};
  EXPECT_THROW(
      segmentAdequacy(p, {Parameterization::kChordLength, false}, config, nullptr, nullptr, &short_list),
      ConfigError);
}

// Targets exact on the circle every 0.1 rad but for one gap of 1.3 rad: the interpolating spline's error in
// the gap turns its tangent there and, through the knots they share, in the segments on either side. The
// sampling slope (the leave-one-out estimate over the segment's length) covers the measured turn there,
// is shared by the gap's neighbours, and is small away from the gap.
TEST(SegmentAdequacy, TheSamplingErrorsSlopeCoversTheTangentBesideAGap) {
  std::vector<double> angles;
  for (double a = 0.0; a < 1.5; a += 0.1) angles.push_back(a);
  const std::size_t gap = angles.size() - 1;  // the segment from angles[gap] to angles[gap + 1]
  for (double a = 2.7; a < 4.2; a += 0.1) angles.push_back(a);
  Points3 targets;
  for (const double a : angles) targets.push_back(onCircle(a));
  const SplineFittingConfig spline{Parameterization::kChordLength, false, EndCondition::kNotAKnot};
  const CubicSpline3 path = interpolateSpline(targets, spline);
  const std::vector<double> noise(path.segmentCount(), 1e-9);  // estimated, but no noise
  const AdequacyConfig config;
  const std::vector<SegmentAdequacy> a =
      segmentAdequacy(targets, spline, config, nullptr, nullptr, &noise, nullptr);
  ASSERT_EQ(a.size(), path.segmentCount());
  const auto measured = [&](std::size_t j) {  // the largest turn from the circle's tangent (radians)
    double worst = 0.0;
    for (int k = 0; k <= 20; ++k) {
      const double u = k / 20.0;
      const Eigen::Vector3d d = path.derivative(j, u).normalized();
      worst = std::max(worst, std::acos(std::min(1.0, d.dot(circleTangent(path.position(j, u))))));
    }
    return worst;
  };
  for (const std::size_t j : {gap - 1, gap, gap + 1}) {
    EXPECT_GT(measured(j), 0.5 * M_PI / 180.0) << j;  // the gap turns them
    EXPECT_GE(std::tan(a[j].tangent_deg * M_PI / 180.0), std::tan(measured(j))) << j;
  }
  EXPECT_DOUBLE_EQ(a[gap - 1].tangent_sampling, a[gap].tangent_sampling);
  EXPECT_DOUBLE_EQ(a[gap + 1].tangent_sampling, a[gap].tangent_sampling);
  for (std::size_t j = 0; j + 4 < gap; ++j) EXPECT_LT(a[j].tangent_deg, 0.1) << j;
  for (std::size_t j = gap + 5; j < a.size(); ++j) EXPECT_LT(a[j].tangent_deg, 0.1) << j;
}

TEST(AdequacyConfig, TheTangentFactorsAreCheckedAndTheCutAndSamplingMayBeLeftOut) {
  AdequacyConfig config;
  EXPECT_NO_THROW(config.validate());
  config.tangent_bias_factor = 0.0;
  config.tangent_sampling_factor = 0.0;
  EXPECT_NO_THROW(config.validate());
  for (const double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    AdequacyConfig c;
    c.tangent_sampling_factor = bad;
    EXPECT_THROW(c.validate(), ConfigError) << bad;
    c = AdequacyConfig{};
    c.tangent_bias_factor = bad;
    EXPECT_THROW(c.validate(), ConfigError) << bad;
  }
  AdequacyConfig zero;
  zero.tangent_factor = 0.0;
  EXPECT_THROW(zero.validate(), ConfigError);
  // With both left out, a segment beside a gap is estimated from the noise alone.
  Points3 p;
  for (int i = 0; i < 8; ++i) p.push_back(onCircle(0.1 * i + (i >= 4 ? 1.0 : 0.0)));
  const std::vector<double> noise(7, 1e-9);
  const std::vector<SegmentAdequacy> a =
      segmentAdequacy(p, {Parameterization::kChordLength, false}, config, nullptr, nullptr, &noise);
  for (const SegmentAdequacy& s : a)
    EXPECT_NEAR(s.tangent_deg, std::atan(config.tangent_factor * 1e-9) * 180.0 / M_PI, 1e-12);
  EXPECT_GT(a[3].tangent_sampling, 0.0);  // computed, not counted
}

}  // namespace
}  // namespace spacecurve::curves
