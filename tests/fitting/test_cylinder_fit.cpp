#include <algorithm>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "support/cylinder_scenes.h"

namespace spacecurve::fitting {
namespace {

using test::axisAngleDeg;
using test::distanceToLine;

// 60-150 targets on a closed wave (2-4 waves of amplitude 20-30, like Table 1's), radius 30-80, axis
// tilted up to 30 degrees and offset up to 20, sigma 0.1, 5 % gross outliers 5-12 off, duplicates, shuffled.
struct WaveCase {
  test::TrueCylinder truth;
  test::Scene scene;
};

WaveCase closedWave(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(30, 80), tilt(0, 30), offset(0, 20), amplitude(20, 30);
  std::uniform_int_distribution<int> targets(60, 150), waves(2, 4);  // one wave is planar: see targetCurve
  const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), tilt(rng), offset(rng));
  const int n = targets(rng);
  const double a = amplitude(rng);
  const int w = waves(rng);
  return {truth, test::targetCurve(truth, n, 2 * M_PI, a, w, 0.1, 0.05, rng)};
}

// The least-squares optimum nearest the truth: refinement started within half a degree of it.
CylinderFitResult optimumNearTruth(const WaveCase& c) {
  CylinderFitConfig near;
  near.axis_prior = c.truth.axis.direction;
  near.axis_prior_max_angle_deg = 0.5;
  return fitCylinder(c.scene.points, nullptr, near);
}

class SparseClosedWave : public ::testing::TestWithParam<unsigned> {};

TEST_P(SparseClosedWave, FindsTheOptimumAndExactlyTheOutliers) {
  const WaveCase c = closedWave(GetParam());
  const CylinderFitResult fit = fitCylinder(c.scene.points);
  // The search finds the global least-squares optimum, not a neighbouring basin.
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, optimumNearTruth(c).model.axis.direction), 1e-4);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, c.truth.axis.direction), 0.3);
  EXPECT_NEAR(fit.model.radius, c.truth.radius, 0.05);
  std::vector<bool> inlier(c.scene.points.size(), false);
  for (const std::size_t i : fit.inliers) inlier[i] = true;
  for (std::size_t i = 0; i < c.scene.points.size(); ++i)
    EXPECT_EQ(inlier[i], !c.scene.outlier[i]) << "point " << i;
  EXPECT_TRUE(fit.model.converged);
  EXPECT_NEAR(fit.model.axis.direction.norm(), 1.0, 1e-12);
}
INSTANTIATE_TEST_SUITE_P(Seeds, SparseClosedWave, ::testing::Range(1u, 21u));

// The axis error of the least-squares fit is statistical (about 2 sigma / (A sqrt(n)) per component):
// over 40 cases, the median is well under 0.15 degrees and at least 90 % are within it.
TEST(SparseClosedWavePopulation, AxisErrorIsWithinTheGoalForNineInTen) {
  std::vector<double> errors;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const WaveCase c = closedWave(seed);
    errors.push_back(axisAngleDeg(fitCylinder(c.scene.points).model.axis.direction, c.truth.axis.direction));
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LE(errors[20], 0.1);
  EXPECT_LE(errors[35], 0.15);  // 36 of 40
}

class OpenSeam : public ::testing::TestWithParam<unsigned> {};

TEST_P(OpenSeam, RecoversTheAxisFrom120To140Degrees) {
  std::mt19937 rng(100 + GetParam());
  std::uniform_real_distribution<double> radius(30, 80), tilt(0, 30), span(120, 140);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), tilt(rng), 5.0);
  // A wavy seam (3 waves of amplitude 20), 60 targets, sigma 0.1. (A branch pipe's saddle seam would be
  // ambiguous: it lies on both pipes.)
  const test::Scene scene = test::targetCurve(truth, 60, span(rng) * M_PI / 180, 20.0, 3, 0.1, 0.0, rng);
  const CylinderFitResult fit = fitCylinder(scene.points);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 0.5);
  EXPECT_TRUE(fit.model.converged);
}
INSTANTIATE_TEST_SUITE_P(Seeds, OpenSeam, ::testing::Range(1u, 11u));

TEST(DenseScan, MillionPointsOn270DegreesWithClutter) {
  std::mt19937 rng(7);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 50.0, 20.0, 10.0);
  const test::Scene scene = test::denseScan(truth, 1000000, 1.5 * M_PI, 150.0, 0.05, 0.2, rng);
  const CylinderFitResult fit = fitCylinder(scene.points);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 0.02);
  EXPECT_NEAR(fit.model.radius, truth.radius, 0.01);
  EXPECT_LE(distanceToLine(truth.axis, fit.model.axis.point), 0.01);
  EXPECT_GE(fit.model.inliers, 790000u);
}

// A dense noisy curve on the cylinder, in order along it: theta in [0, span) (closed) or [0, span] (open),
// height pitch * theta + amplitude * sin(waves * theta), noise sigma per coordinate. A lone seam scanned
// densely: no surface around it, so no surface normals.
Points3 denseCurve(const test::TrueCylinder& c, std::size_t n, double span, double pitch, double amplitude,
                   int waves, double sigma, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  const bool closed = span >= 2 * M_PI - 1e-9;
  Points3 points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = span * static_cast<double>(i) / static_cast<double>(closed ? n : n - 1);
    points.push_back(c.at(theta, pitch * theta + amplitude * std::sin(waves * theta)) +
                     Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return points;
}

// A closed wave seam like make_big_cloud.py's (radius 50, amplitude 15, 2 waves, sigma 0.02) seen along
// the horizontal diagonal is a parabola, close to a circle of radius ~56 (rms 0.7, all within 1 % of the
// diagonal): the cylinder the PCA-normal pairs used to find. Tilted 0-30 degrees, offset 0-20, 10^4-10^5
// points: the true cylinder, through the direction search.
class DenseClosedSeam : public ::testing::TestWithParam<unsigned> {};

TEST_P(DenseClosedSeam, RecoversTheTrueCylinder) {
  std::mt19937 rng(300 + GetParam());
  std::uniform_real_distribution<double> radius(30, 80), tilt(0, 30), offset(0, 20), amplitude(0.2, 0.4);
  std::uniform_int_distribution<int> waves(2, 3);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, GetParam() == 1 ? 50.0 : radius(rng),
                                                        GetParam() == 1 ? 0.0 : tilt(rng), offset(rng));
  const double a = GetParam() == 1 ? 15.0 : amplitude(rng) * truth.radius;
  const int w = GetParam() == 1 ? 2 : waves(rng);
  const std::size_t n = GetParam() % 2 ? 100000 : 10000;
  const Points3 points = denseCurve(truth, n, 2 * M_PI, 0.0, a, w, 0.02, rng);
  const CylinderFitResult fit = fitCylinder(points);
  EXPECT_FALSE(fit.used_normals);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 0.5);
  EXPECT_NEAR(fit.model.radius, truth.radius, 0.005 * truth.radius);
  EXPECT_LE(distanceToLine(truth.axis, fit.model.axis.point), 0.005 * truth.radius);
  EXPECT_LE(fit.model.rms, 0.03);  // sigma 0.02 per coordinate: about 0.02 across the surface
  EXPECT_GE(fit.model.inliers, 99 * n / 100);
}
INSTANTIATE_TEST_SUITE_P(Seeds, DenseClosedSeam, ::testing::Range(1u, 7u));

// An open helix of 1.5 turns (pitch: 0.6 radius a turn) with a small wave on it, 3 * 10^4 points.
class DenseOpenHelix : public ::testing::TestWithParam<unsigned> {};

TEST_P(DenseOpenHelix, RecoversTheTrueCylinder) {
  std::mt19937 rng(400 + GetParam());
  std::uniform_real_distribution<double> radius(30, 80), tilt(0, 30), offset(0, 20);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), tilt(rng), offset(rng));
  const double pitch = 0.6 * truth.radius / (2 * M_PI);
  const Points3 points = denseCurve(truth, 30000, 3 * M_PI, pitch, 0.05 * truth.radius, 3, 0.02, rng);
  const CylinderFitResult fit = fitCylinder(points);
  EXPECT_FALSE(fit.used_normals);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 0.5);
  EXPECT_NEAR(fit.model.radius, truth.radius, 0.005 * truth.radius);
  EXPECT_LE(fit.model.rms, 0.03);
}
INSTANTIATE_TEST_SUITE_P(Seeds, DenseOpenHelix, ::testing::Range(1u, 5u));

TEST(DenseSeam, IsDeterministicForAnyThreadCountAndADenseSurfaceKeepsItsNormals) {
  std::mt19937 rng(11);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 50.0, 15.0, 5.0);
  const Points3 points = denseCurve(truth, 50000, 2 * M_PI, 0.0, 15.0, 2, 0.02, rng);
  CylinderFitConfig one, two;
  one.num_threads = 1;
  two.num_threads = 2;
  const CylinderFitResult a = fitCylinder(points, nullptr, one), b = fitCylinder(points, nullptr, two);
  EXPECT_EQ(a.model.axis.direction, b.model.axis.direction);
  EXPECT_EQ(a.model.axis.point, b.model.axis.point);
  EXPECT_EQ(a.model.radius, b.model.radius);
  EXPECT_EQ(a.inliers, b.inliers);
  // A dense partial scan of the surface is not taken for a curve: its PCA normals are used.
  const test::Scene scan = test::denseScan(truth, 20000, 4.0, 80.0, 0.05, 0.1, rng);
  const CylinderFitResult surface = fitCylinder(scan.points);
  EXPECT_TRUE(surface.used_normals);
  EXPECT_LE(axisAngleDeg(surface.model.axis.direction, truth.axis.direction), 0.05);
}

TEST(CylinderFit, ExactPointsAreFitExactly) {
  std::mt19937 rng(3);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 40.0, 12.0, 3.0);
  const test::Scene scene = test::targetCurve(truth, 40, 2 * M_PI, 15.0, 2, 0.0, 0.0, rng);
  const CylinderFitResult fit = fitCylinder(scene.points);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 1e-7);
  EXPECT_NEAR(fit.model.radius, 40.0, 1e-8);
  EXPECT_LE(distanceToLine(truth.axis, fit.model.axis.point), 1e-8);
  EXPECT_LE(fit.model.rms, 1e-8);
}

TEST(CylinderFit, IsDeterministicForASeedAndAnyThreadCount) {
  std::mt19937 rng(5);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 40.0, 12.0, 3.0);
  const test::Scene scene = test::denseScan(truth, 20000, 4.0, 80.0, 0.05, 0.1, rng);
  CylinderFitConfig one, two;
  one.num_threads = 1;
  two.num_threads = 2;
  const CylinderFitResult a = fitCylinder(scene.points, nullptr, one),
                          b = fitCylinder(scene.points, nullptr, two);
  EXPECT_EQ(a.model.axis.direction, b.model.axis.direction);
  EXPECT_EQ(a.model.axis.point, b.model.axis.point);
  EXPECT_EQ(a.model.radius, b.model.radius);
  EXPECT_EQ(a.inliers, b.inliers);
}

TEST(CylinderFit, UsesGivenNormals) {
  std::mt19937 rng(9);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 25.0, 25.0, 3.0);
  Points3 points, normals;
  std::uniform_real_distribution<double> theta(0, 4.0), height(-30, 30);
  for (int i = 0; i < 500; ++i) {
    const double t = theta(rng);
    points.push_back(truth.at(t, height(rng)));
    normals.push_back((i % 2 ? -1.0 : 1.0) * truth.normalAt(t));  // either sign
  }
  const CylinderFitResult fit = fitCylinder(points, &normals);
  EXPECT_TRUE(fit.used_normals);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 1e-6);
  EXPECT_NEAR(fit.model.radius, 25.0, 1e-6);
}

TEST(CylinderFit, AxisPriorAndRadiusLimitsAreHonoured) {
  std::mt19937 rng(21);
  const test::TrueCylinder truth = test::tiltedCylinder(rng, 40.0, 10.0, 3.0);
  const test::Scene scene = test::targetCurve(truth, 80, 2 * M_PI, 25.0, 3, 0.1, 0.0, rng);
  CylinderFitConfig config;
  config.axis_prior = Eigen::Vector3d::UnitZ();
  config.axis_prior_max_angle_deg = 15.0;
  EXPECT_LE(
      axisAngleDeg(fitCylinder(scene.points, nullptr, config).model.axis.direction, truth.axis.direction),
      0.15);
  config.radius_min = 60.0;
  config.radius_max = 90.0;
  try {
    fitCylinder(scene.points, nullptr, config);
    FAIL() << "expected NoModelError";
  } catch (const NoModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no cylinder found"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inliers"), std::string::npos) << e.what();
  }
}

TEST(CylinderFit, RejectsTooFewCollinearAndFlatNonCircularPoints) {
  Points3 five{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  EXPECT_THROW(fitCylinder(five), DataError);
  Points3 line;
  for (int i = 0; i < 50; ++i) line.emplace_back(i, 2.0 * i, -i);
  EXPECT_THROW(fitCylinder(line), DegenerateError);
  Points3 grid;  // a square grid on a tilted plane: no circle holds it
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) grid.emplace_back(i, j, 0.5 * i + 0.25 * j);
  try {
    fitCylinder(grid);
    FAIL() << "expected DegenerateError";
  } catch (const DegenerateError& e) {
    EXPECT_NE(std::string(e.what()).find("on one plane but on no circle"), std::string::npos) << e.what();
  }
  Points3 circle;  // a flat circle is a valid cylinder section: axis along the plane normal
  for (int i = 0; i < 30; ++i) circle.emplace_back(3 + 20 * std::cos(i * 0.2), 20 * std::sin(i * 0.2), 7.0);
  const CylinderFitResult fit = fitCylinder(circle);
  EXPECT_NEAR(fit.model.radius, 20.0, 1e-9);
  EXPECT_LE(axisAngleDeg(fit.model.axis.direction, Eigen::Vector3d::UnitZ()), 1e-9);
}

}  // namespace
}  // namespace spacecurve::fitting

namespace spacecurve::fitting {
namespace {

// A 2-period closed wave z = A cos 2t on radius R also lies on the parabolic cylinder z = A (1 - 2 y^2 /
// R^2), about a circular cylinder of radius R^2 / (4 A) across the true axis; targets displaced radially
// where the wave crosses that cylinder's axis (t near 0 and pi) slide along its surface. The fit must still
// return the cylinder the targets go round.
TEST(TwoPeriodClosedWave, TheCylinderTheLoopGoesRoundWinsOverTheOneAcrossIt) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    const test::TrueCylinder truth = test::tiltedCylinder(rng, 52.0, 20.0, 10.0);
    const double amplitude = 6.5;
    std::uniform_real_distribution<double> angle(0.0, 2 * M_PI), side(-0.15, 0.15), move(4.0, 6.0);
    std::normal_distribution<double> noise(0.0, 0.15);
    const auto at = [&](double t, double radial) {
      const Eigen::Vector3d out = std::cos(t) * truth.e1 + std::sin(t) * truth.e2;
      return Eigen::Vector3d(truth.axis.point + (truth.radius + radial) * out +
                             amplitude * std::cos(2 * t) * truth.axis.direction +
                             Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    };
    Points3 points;
    for (int i = 0; i < 150; ++i) points.push_back(at(angle(rng), 0.0));
    for (int i = 0; i < 6; ++i) points.push_back(at((i % 2) * M_PI + side(rng), move(rng)));
    const CylinderFitResult fit = fitCylinder(points, nullptr, CylinderFitConfig{});
    EXPECT_NEAR(fit.model.radius, truth.radius, 0.5) << "seed " << seed;
    EXPECT_LT(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 1.0) << "seed " << seed;
    EXPECT_LT(distanceToLine(truth.axis, fit.model.axis.point), 0.5) << "seed " << seed;
    EXPECT_LE(fit.inliers.size(), 150u) << "seed " << seed << ": an outlier taken for a target";
  }
}

}  // namespace
}  // namespace spacecurve::fitting

namespace spacecurve::fitting {
namespace {

// `count` points of `truth` at uniformly random angles in [0, arc) and heights in [0, height) (none drawn for
// 0), with noise `sigma` per coordinate.
Points3 onArc(const test::TrueCylinder& truth, double arc, double height, int count, double sigma,
              std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Points3 points;
  for (int i = 0; i < count; ++i) {
    const double t = arc * unit(rng), h = height > 0.0 ? height * unit(rng) : 0.0;
    points.push_back(truth.at(t, h) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return points;
}

// A seam without axial wave: a circular arc of 35-50 degrees on one plane, with noise. The cylinder it
// lies on has its axis along the plane's normal through the circle's centre (refinement from the direction
// search used to drift to a radius past the limits: "no cylinder found").
TEST(PlanarArc, TheArcsOwnCylinderIsFoundWhereRefinementWouldDrift) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(40.0, 95.0), span(35.0, 50.0);
    const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), 25.0, 10.0);
    const double arc = span(rng) * M_PI / 180.0;
    const Points3 points = onArc(truth, arc, 0.0, 90, 0.08, rng);
    CylinderFitResult fit;
    ASSERT_NO_THROW(fit = fitCylinder(points, nullptr, CylinderFitConfig{})) << "seed " << seed;
    EXPECT_NEAR(fit.model.radius, truth.radius, 0.03 * truth.radius) << "seed " << seed;
    EXPECT_LT(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 3.0) << "seed " << seed;
    EXPECT_GE(fit.inliers.size(), 85u) << "seed " << seed;
  }
}

// Targets on a band of a cylinder 30-40 degrees wide (20 high, so the cylinder is determined): its radius
// is past the points' extent, and every candidate used to leave [0, extent] ("no cylinder found"). Without
// radius_max the search goes on up to 5 times the extent (wide_radius); with it, the limit holds. A wide
// cylinder must hold 80 % of the points.
TEST(ShortArc, ARadiusPastThePointsExtentIsFoundUnlessRadiusMaxForbidsIt) {
  int refused = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(70.0, 95.0), span(30.0, 40.0), unit(0.0, 1.0);
    const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), 25.0, 10.0);
    const double arc = span(rng) * M_PI / 180.0;
    const Points3 points = onArc(truth, arc, 20.0, 150, 0.05, rng);
    CylinderFitResult fit;
    ASSERT_NO_THROW(fit = fitCylinder(points, nullptr, CylinderFitConfig{})) << "seed " << seed;
    EXPECT_TRUE(fit.wide_radius) << "seed " << seed;
    EXPECT_NEAR(fit.model.radius, truth.radius, 0.02 * truth.radius) << "seed " << seed;
    EXPECT_LT(axisAngleDeg(fit.model.axis.direction, truth.axis.direction), 1.0) << "seed " << seed;
    EXPECT_GE(fit.inliers.size(), 145u) << "seed " << seed;
    CylinderFitConfig limited;
    limited.radius_max = 0.9 * truth.radius;
    EXPECT_THROW(fitCylinder(points, nullptr, limited), NoModelError) << "seed " << seed;
    // A third of the points again, 5-15 off the surface: a wide cylinder would hold 75 %, under its 80 %.
    Points3 cluttered = points;
    std::uniform_real_distribution<double> off(5.0, 15.0);
    for (int i = 0; i < 50; ++i) cluttered.push_back(truth.at(arc * unit(rng), 20.0 * unit(rng), off(rng)));
    try {  // the clutter may widen the extent past the radius: then the fit is not a wide one
      EXPECT_FALSE(fitCylinder(cluttered, nullptr, CylinderFitConfig{}).wide_radius) << "seed " << seed;
    } catch (const NoModelError&) {
      ++refused;
    }
  }
  EXPECT_GE(refused, 4);
}

// A seam whose axial wave runs about one period per turn is nearly the cylinder's section by a tilted plane:
// an ellipse on one plane and on the cylinder. Here exactly so (height R tan(tilt) cos(t - phase), 200-260
// degrees of it, tilt 10-20 degrees). The circle in that plane misses the ellipse by up to
// R (1 / cos(tilt) - 1) / 2 (0.4-3.1 for these radii and tilts) and kept every point at the coarse threshold;
// it was taken as the arc's own cylinder over the true one, which holds the points at their noise (layout
// seed 14822). An ellipse lies on two cylinders of its minor semi-axis, their axes mirrored about the plane's
// normal: the points cannot tell them apart, either is right. 7 of the 8 seeds: the direction search may miss
// the true cylinder on one (seed 8 under clang, whose only free contender is a wrong one), and then the
// circle rightly wins; 8 of 8 under gcc. Without the threshold comparison 3 of 8 came out right (gcc).
TEST(PlanarArc, AnEllipseOnATiltedPlaneIsFittedOnItsCylinderNotThePlanesCircle) {
  int on_cylinder = 0;
  std::string missed;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(50.0, 95.0), span(200.0, 260.0), tilt(10.0, 20.0),
        unit(0.0, 1.0);
    const test::TrueCylinder truth = test::tiltedCylinder(rng, radius(rng), 25.0, 10.0);
    const double arc = span(rng) * M_PI / 180.0, slope = std::tan(tilt(rng) * M_PI / 180.0);
    const double phase = 2.0 * M_PI * unit(rng), sigma = 0.09;
    std::normal_distribution<double> noise(0.0, sigma);
    Points3 points;
    for (int i = 0; i < 120; ++i) {
      const double t = arc * unit(rng);
      points.push_back(truth.at(t, truth.radius * slope * std::cos(t - phase)) +
                       Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    const Eigen::Vector3d d = truth.axis.direction,
                          u = std::cos(phase) * truth.e1 + std::sin(phase) * truth.e2;
    const Eigen::Vector3d normal = (d - slope * u).normalized();  // the plane (q - p) . d = slope (q - p) . u
    const Eigen::Vector3d mirrored = 2.0 * d.dot(normal) * normal - d;
    CylinderFitResult fit;
    ASSERT_NO_THROW(fit = fitCylinder(points, nullptr, CylinderFitConfig{})) << "seed " << seed;
    const double axis_error =
        std::min(axisAngleDeg(fit.model.axis.direction, d), axisAngleDeg(fit.model.axis.direction, mirrored));
    if (!fit.planar_arc && std::abs(fit.model.radius - truth.radius) <= 0.01 * truth.radius &&
        axis_error < 1.0 && fit.model.rms < 2.0 * sigma && fit.inliers.size() >= 115u)
      ++on_cylinder;
    else
      missed += " " + std::to_string(seed) + (fit.planar_arc ? " (the plane's circle)" : "");
  }
  EXPECT_GE(on_cylinder, 7) << "not on the true cylinder, seeds:" << missed;
}

}  // namespace
}  // namespace spacecurve::fitting
