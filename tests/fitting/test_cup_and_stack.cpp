// Analytic scenes of issue 19's tabletop clutter, made here with their truth:
// - an open cup seen by a camera outside it: the outer wall's camera-facing side (r 42), through the opening
//   the inside of the far wall (r 34, an 8 mm wall, as the mOSD mugs measure) and a lid-like rim ring on top
//   (normals along the axis, within the threshold of the wall); with the camera given as the viewpoint the
//   fit is the outer wall and takes neither the inside, the rim nor the table; without it one fit of both
//   walls settles between them (what the viewpoint is for); the same cup a million units from the origin;
// - a trough seen from above (only its concave inside visible) and a pipe seen from inside: the viewpoint
//   must not throw their only surface away;
// - a pot (r 90) standing on a tin (r 99) on one axis: two cylinders, each with its own radius and points,
//   on most seeds (see the test).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/fitting/cylinder_fit.h"
#include "spacecurve/fitting/cylinder_segmentation.h"

namespace spacecurve::fitting {
namespace {

constexpr double kOuter = 42.0, kInner = 34.0, kHeight = 100.0;
const Eigen::Vector3d kCamera(0.0, -600.0, 350.0);  // above the table, looking at the cup at the origin

// label 1: outer wall, 2: inside, 0: table.
Points3 cupScene(std::vector<int>& label) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.5);
  Points3 p;
  const auto add = [&](const Eigen::Vector3d& x, int l) {
    p.push_back(x + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    label.push_back(l);
  };
  for (int i = 0; i < 8000; ++i) {  // the outer wall's side the camera sees (-y; 162 of its 172 degrees)
    const double t = M_PI * (1.05 + 0.9 * u(rng)), h = kHeight * u(rng);
    add({kOuter * std::cos(t), kOuter * std::sin(t), h}, 1);
  }
  for (int i = 0; i < 5000; ++i) {  // the inside of the far wall (+y), its upper part seen over the rim
    const double t = M_PI * u(rng), h = kHeight * (0.35 + 0.65 * u(rng));
    add({kInner * std::cos(t), kInner * std::sin(t), h}, 2);
  }
  for (int i = 0; i < 1500; ++i) {  // a rim ring on top, r 34-44: normals along the axis
    const double t = 2 * M_PI * u(rng), r = 34 + 10 * u(rng);
    add({r * std::cos(t), r * std::sin(t), kHeight}, 3);
  }
  for (int i = 0; i < 8000; ++i) add({-200 + 400 * u(rng), -200 + 400 * u(rng), 0}, 0);
  return p;
}

double tiltDeg(const Eigen::Vector3d& d) {
  return std::acos(std::min(1.0, std::abs(d.normalized().z()))) * 180 / M_PI;
}

TEST(CupAndStack, SeenFromItsViewpointTheCupIsItsOuterWall) {
  std::vector<int> label;
  const Points3 points = cupScene(label);
  for (std::size_t i = 0; i < points.size(); ++i) {  // the outer wall's points face the camera
    if (label[i] == 1) {
      ASSERT_GT((kCamera - points[i]).dot(Eigen::Vector3d(points[i].x(), points[i].y(), 0)), 0.0);
    }
  }
  CylinderFitConfig config;
  config.radius_max = 100;
  config.viewpoint = kCamera;
  const CylinderFitResult cup = fitCylinder(points, nullptr, config);
  EXPECT_NEAR(cup.model.radius, kOuter, 0.5);
  EXPECT_LE(tiltDeg(cup.model.axis.direction), 0.5);
  std::size_t count[4] = {0, 0, 0, 0};
  for (const std::size_t i : cup.inliers) ++count[label[i]];
  EXPECT_GE(count[1], 7000u);
  EXPECT_EQ(count[2], 0u) << "the inside";
  // About 700 rim points and 30 of the table's (its camera side) lie within the threshold of the wall; only
  // those at the very edge, where a normal from 20 neighbours blends both surfaces, may stay.
  std::size_t rim_near = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    rim_near += label[i] == 3 && std::abs(points[i].head<2>().norm() - kOuter) <= cup.model.threshold;
  EXPECT_GE(rim_near, 500u);
  EXPECT_LE(count[3], rim_near / 5) << "the rim";
  EXPECT_LE(count[3] + count[0], count[1] / 50) << "the rim and the table";

  // The same scene and camera a million units away (fitCylinder centres and scales such points).
  const Eigen::Vector3d far(0.0, 2e6, 0.0);  // behind the cup: a viewpoint left unmoved sees its inside
  Points3 moved = points;
  for (auto& x : moved) x += far;
  CylinderFitConfig far_config = config;
  far_config.viewpoint = kCamera + far;
  const CylinderFitResult far_cup = fitCylinder(moved, nullptr, far_config);
  EXPECT_NEAR(far_cup.model.radius, kOuter, 0.5);

  CylinderFitConfig bad;
  bad.viewpoint = Eigen::Vector3d(0.0, std::nan(""), 0.0);
  EXPECT_THROW(bad.validate(), ConfigError);

  // Without the viewpoint nothing tells the inside from the outside: the near outer arc and the far inner
  // arc lie on opposite sides of the axis, and a circle between their radii shifted towards the camera
  // passes through both. Documents why the CLI passes a scan's viewpoint.
  config.viewpoint.reset();
  const CylinderFitResult blind = fitCylinder(points, nullptr, config);
  EXPECT_GT(std::abs(blind.model.radius - kOuter), 1.0);

  // The PCL-style class takes it as pcl::NormalEstimation does.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& x : points) cloud->push_back(pcl::PointXYZ(float(x.x()), float(x.y()), float(x.z())));
  CylinderSegmentation<pcl::PointXYZ> seg;
  seg.setInputCloud(cloud);
  seg.setRadiusLimits(0, 100);
  seg.setViewPoint(float(kCamera.x()), float(kCamera.y()), float(kCamera.z()));
  EXPECT_NEAR(seg.segment().model.radius, kOuter, 0.5);
}

// Only the concave side seen: a half-pipe lying open side up under a camera above it, and a pipe's inside
// seen from a viewpoint on its axis. Either way that side is the surface.
TEST(CupAndStack, AConcaveSideSeenAloneIsTheSurface) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.3);
  Points3 trough;
  for (int i = 0; i < 20000; ++i) {  // r 60 about the x axis at z 100, its lower half, from x 0 to 300
    const double t = M_PI * (1.05 + 0.9 * u(rng)), x = 300 * u(rng);
    trough.emplace_back(x + noise(rng), 60 * std::cos(t) + noise(rng), 100 + 60 * std::sin(t) + noise(rng));
  }
  CylinderFitConfig config;
  config.radius_max = 200;
  config.viewpoint = Eigen::Vector3d(150, 0, 600);
  const CylinderFitResult fit = fitCylinder(trough, nullptr, config);
  EXPECT_NEAR(fit.model.radius, 60, 0.5);
  EXPECT_GE(fit.inliers.size(), 18000u);

  Points3 pipe;
  for (int i = 0; i < 20000; ++i) {  // r 80 about z, all the way round
    const double t = 2 * M_PI * u(rng), z = 400 * u(rng);
    pipe.emplace_back(80 * std::cos(t) + noise(rng), 80 * std::sin(t) + noise(rng), z + noise(rng));
  }
  config.viewpoint = Eigen::Vector3d(0, 0, 200);
  const CylinderFitResult inside = fitCylinder(pipe, nullptr, config);
  EXPECT_NEAR(inside.model.radius, 80, 0.5);
  EXPECT_GE(inside.inliers.size(), 18000u);
}

// One scan of a pot standing on a tin: the same axis, radii 90 and 99, the camera-facing halves. Before,
// any two coaxial cylinders of radii within 25 % were one, so the tin under the pot was never found (mOSD
// learn41). Now they are two on most seeds, not all: on 5 of 16 seeds (gcc) the best candidate is a cylinder
// tilted 4 degrees through the tin's foot and the pot's top, which holds 12,000 points of both within 3 mm,
// and the pot is never extracted. The test holds the rate, which the old rule made 0.
TEST(CupAndStack, APotOnATinIsTwoCylindersOnMostSeeds) {
#ifdef SPACECURVE_SANITIZED_BUILD
  GTEST_SKIP() << "12 fits of 18,000 points: a minute under the sanitizers; the Release suite runs it";
#endif
  struct Part {
    double radius, bottom, top;
  };
  const Part parts[2] = {{99.0, 0.0, 80.0}, {90.0, 80.0, 200.0}};  // the tin, the pot on it
  int both = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> noise(0, 0.5);
    Points3 points;
    std::vector<int> label;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 9000; ++i) {
        const double t = M_PI * (1 + u(rng)), h = parts[k].bottom + (parts[k].top - parts[k].bottom) * u(rng);
        points.emplace_back(parts[k].radius * std::cos(t) + noise(rng),
                            parts[k].radius * std::sin(t) + noise(rng), h + noise(rng));
        label.push_back(k);
      }
    CylinderFitConfig config;
    config.radius_max = 150;
    const std::vector<CylinderFitResult> all = fitCylinders(points, nullptr, config, 10);
    bool seen[2] = {false, false};
    for (const CylinderFitResult& c : all) {
      std::size_t count[2] = {0, 0};
      for (const std::size_t i : c.inliers) ++count[label[i]];
      const int owner = count[1] > count[0] ? 1 : 0;
      if (count[owner] >= 0.95 * static_cast<double>(c.inliers.size()) &&
          std::abs(c.model.radius - parts[owner].radius) <= 0.5)
        seen[owner] = true;
    }
    both += seen[0] && seen[1];
  }
  EXPECT_GE(both, 6) << both << " of 12 seeds gave the tin and the pot each with its own radius and points";
}

}  // namespace
}  // namespace spacecurve::fitting
