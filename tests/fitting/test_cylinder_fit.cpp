#include <algorithm>
#include <random>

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
  for (std::size_t i = 0; i < c.scene.points.size(); ++i) EXPECT_EQ(inlier[i], !c.scene.outlier[i]) << "point " << i;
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
  const CylinderFitResult a = fitCylinder(scene.points, nullptr, one), b = fitCylinder(scene.points, nullptr, two);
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
  EXPECT_LE(axisAngleDeg(fitCylinder(scene.points, nullptr, config).model.axis.direction, truth.axis.direction), 0.15);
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
