// Issue 19 on real Kinect scans nobody here made: the mOSD learn scenes (cans, cups, tins, pots and bowls on
// a table, per-point object labels; tools/bench/osd_scenes.h says which objects are cylinders, decided by
// hand, and what a hit is: 60 % of the inliers on one cylindrical object, radius within 5 mm and axis within
// 5 degrees of that object's own least-squares cylinder). As `spacecurve fit-cylinder --radius-max 0.1
// [--all]` runs: plane removal "auto", then the fit. In every scene, with the table and with its labelled
// points removed, the top cylinder is a hit (seeds 1 and 2 here; the 10-seed sweep is scripts/osd_score.sh).
// With --all (seed 1) every cylinder found is scored too: the issue asks for 90 % recall and 95 % precision,
// asserted here. Skipped where ../shared/data/osd is absent.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "osd_tools.h"

namespace spacecurve::bench {
namespace {

TEST(OsdScenes, TopCylinderIsRealAndAllFindsNineInTen) {
#ifdef SPACECURVE_SANITIZED_BUILD
  GTEST_SKIP() << "72 fits of 300,000-point scans: minutes under the sanitizers; the Release suite runs it";
#endif
  const std::string dir = std::string(SPACECURVE_SHARED_DATA_DIR) + "/osd";
  if (!std::filesystem::exists(dir + "/learn33.pcd"))
    GTEST_SKIP() << dir << " is absent (the mOSD learn scenes)";
  std::size_t cylinders = 0, found = 0, reported = 0, real = 0;
  for (const std::string& name : osdSceneNames()) {
    const OsdScene scene = loadOsdScene(dir, name);
    const std::vector<std::size_t> objects = scene.objectsOnly();
    for (const bool table : {true, false}) {
      Points3 points;
      if (table) {
        points = scene.points;
      } else {
        for (const std::size_t i : objects) points.push_back(scene.points[i]);
      }
      const std::vector<std::size_t>* subset = table ? nullptr : &objects;
      const std::string what = name + (table ? " with table" : " objects only");
      for (const std::uint64_t seed : {1u, 2u}) {
        const ToolRun top = runSpacecurve(points, seed, false, 2);
        ASSERT_FALSE(top.cylinders.empty()) << what << ", seed " << seed << ": " << top.error;
        const Score s = scoreCylinder(scene, top.cylinders.front(), subset);
        EXPECT_TRUE(s.hit) << what << ", seed " << seed << ": object " << s.object << " ("
                           << 100 * s.on_object << " % of the inliers), radius error "
                           << 1000 * s.radius_error << " mm, axis error " << s.axis_error_deg << " deg";
      }
      const ToolRun all = runSpacecurve(points, 1, true, 2);
      std::set<int> hit;
      for (const Reported& r : all.cylinders) {
        const Score s = scoreCylinder(scene, r, subset);
        ++reported;
        real += s.hit;
        if (s.hit) hit.insert(s.object);
      }
      cylinders += scene.cylinders();
      found += hit.size();
    }
  }
  EXPECT_GE(100 * found, 90 * cylinders) << found << " of " << cylinders << " cylindrical objects found";
  EXPECT_GE(100 * real, 95 * reported) << real << " of " << reported << " reported cylinders real";
}

}  // namespace
}  // namespace spacecurve::bench
