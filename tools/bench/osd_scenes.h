#pragma once
// The mOSD learn scenes (learn33..learn44: cans, cups, tins, pots and bowls on a table, Kinect, metres) with
// their per-point object labels, each labelled object's own least-squares cylinder (fitted here, outer side
// surface only, independently of the fitting module: osd_scenes.cpp, outerSide, says why; before 2026-12-25
// it fitted every side point, a cup's inside seen through its opening included), the objects declared
// cylinders by hand, and the scoring of
// issue 19: a reported cylinder is a hit when at least 60 % of its inliers lie on one labelled cylindrical
// object and its radius is within 5 mm and its axis within 5 degrees of that object's own fit.
// Shared by tools/bench/bench_osd.cpp and tests/fitting/test_osd_scenes.cpp.

#include <cstddef>
#include <string>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve::bench {

/// An object's own cylinder: a trimmed least-squares fit of its points (lid and handles trimmed away).
struct ObjectTruth {
  int object = 0;          ///< merged label (label / 10): 2, 3, ...
  bool cylinder = false;   ///< declared a cylinder by hand (osd_scenes.cpp, kCylinders)
  std::size_t points = 0;  ///< the object's points in the scene
  Axis axis;
  double radius = 0.0;
  double side_fraction = 0.0;  ///< fraction of its points the trimmed fit kept (its side surface)
  double rms = 0.0;            ///< of the kept points
};

/// One scene: its finite points, each one's merged label (1 table, >= 2 objects), and the objects' truths.
struct OsdScene {
  std::string name;  ///< "learn33"
  Points3 points;
  std::vector<int> object;
  std::vector<ObjectTruth> truths;
  /// The same scene without the table's labelled points: `points[kept[k]]` is the k-th point.
  std::vector<std::size_t> objectsOnly() const;
  std::size_t cylinders() const;
};

/// The learn scenes' names, learn33 .. learn44.
std::vector<std::string> osdSceneNames();

/// Reads `<dir>/<name>.pcd` and fits every object's truth. Throws std::runtime_error if it cannot.
OsdScene loadOsdScene(const std::string& dir, const std::string& name);

/// A reported cylinder and its inliers (indices into the points given to the tool).
struct Reported {
  Axis axis;
  double radius = 0.0;
  std::vector<std::size_t> inliers;
};

/// How one reported cylinder scores against the scene.
struct Score {
  bool hit = false;
  int object = 0;             ///< the object holding most of its inliers (1: the table)
  double on_object = 0.0;     ///< fraction of its inliers on that object
  double radius_error = 0.0;  ///< |r - r_truth| in metres, against that object's own fit
  double axis_error_deg = 0.0;
};

/// `inliers` index `points` of the scene or, when `subset` is not null, `points[(*subset)[i]]`.
Score scoreCylinder(const OsdScene& scene, const Reported& r, const std::vector<std::size_t>* subset);

}  // namespace spacecurve::bench
