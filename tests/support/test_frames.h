#pragma once
// Rotations that stress the robot conventions: KUKA's Euler singularity (B = +-90 degrees, exactly and next
// to it), rotation vectors at and next to pi, the identity, half-turns about the axes, and random frames.
// Each is built from Eigen::AngleAxis products, so its angles are known without any code under test.

#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace spacecurve::test {

struct TestFrame {
  const char* name;
  Eigen::Matrix3d rotation;
};

inline Eigen::Matrix3d zyx(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline std::vector<TestFrame> stressFrames(int random_count = 200) {
  std::vector<TestFrame> frames = {
      {"identity", Eigen::Matrix3d::Identity()},
      {"B = +90 exactly", zyx(0.7, M_PI / 2, -1.1)},
      {"B = -90 exactly", zyx(-2.5, -M_PI / 2, 0.4)},
      {"B = +90, A = C = 0", zyx(0, M_PI / 2, 0)},
      {"B = 90 - 1e-9 rad", zyx(1.3, M_PI / 2 - 1e-9, 2.9)},
      {"B = -90 + 1e-7 rad", zyx(-0.2, -M_PI / 2 + 1e-7, -3.0)},
      {"B = 90 - 1e-5 rad", zyx(3.1, M_PI / 2 - 1e-5, 0.5)},
      {"A = C = 180", zyx(M_PI, 0.3, M_PI)},
      {"pi about x", Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix()},
      {"pi about -y", Eigen::AngleAxisd(M_PI, -Eigen::Vector3d::UnitY()).toRotationMatrix()},
      {"pi about (1,-2,3)",
       Eigen::AngleAxisd(M_PI, Eigen::Vector3d(1, -2, 3).normalized()).toRotationMatrix()},
      {"pi - 1e-9 about (-1,2,-3)",
       Eigen::AngleAxisd(M_PI - 1e-9, Eigen::Vector3d(-1, 2, -3).normalized()).toRotationMatrix()},
      {"pi - 1e-9 about (0,0,-1)",
       Eigen::AngleAxisd(M_PI - 1e-9, -Eigen::Vector3d::UnitZ()).toRotationMatrix()},
      {"1e-9 rad about (2,1,0)",
       Eigen::AngleAxisd(1e-9, Eigen::Vector3d(2, 1, 0).normalized()).toRotationMatrix()},
  };
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < random_count; ++i) {
    Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    frames.push_back({"random", q.normalized().toRotationMatrix()});
  }
  return frames;
}

/// The angle of the rotation taking `a` to `b`, radians (well conditioned for small angles).
inline double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(a.transpose() * b).normalized()).angle();
}

}  // namespace spacecurve::test
