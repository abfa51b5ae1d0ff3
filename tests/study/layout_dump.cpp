#include "layout_dump.h"

#include <cstdio>
#include <fstream>

#include "spacecurve/common/error.h"
#include "spacecurve/io/point_writer.h"

namespace spacecurve::test {

namespace {

std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw OutputError(path + ": cannot be written; expected a writable folder");
  out.precision(10);
  return out;
}

void writeTruth(const std::string& path, const CurveTruth& truth) {
  std::ofstream out = open(path);
  out << "s,x,y,z,tx,ty,tz,nx,ny,nz\n";
  for (const TruthSample& t : truth.samples())
    out << t.s << ',' << t.p.x() << ',' << t.p.y() << ',' << t.p.z() << ',' << t.tangent.x() << ','
        << t.tangent.y() << ',' << t.tangent.z() << ',' << t.normal.x() << ',' << t.normal.y() << ','
        << t.normal.z() << '\n';
}

void writePoses(const std::string& path, const planner::PlanResult& plan, const LayoutEvaluation& e) {
  std::ofstream out = open(path);
  out << "index,segment,u,x,y,z,kx,ky,kz,s_true,distance,tangent_deg\n";
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    const poses::Pose& p = plan.poses[k];
    out << k << ',' << p.segment << ',' << p.u << ',' << p.position().x() << ',' << p.position().y() << ','
        << p.position().z() << ',' << p.k().x() << ',' << p.k().y() << ',' << p.k().z() << ',' << e.pose_s[k]
        << ',' << e.pose_distance[k] << ',' << e.pose_tangent_deg[k] << '\n';
  }
}

void writeSegments(const std::string& path, const LayoutEvaluation& e, const planner::PlanResult& plan) {
  std::ofstream out = open(path);
  out << "segment,s0,s1,max_distance,max_tangent_deg,exceeds_tolerance,estimate,flagged,tangent_estimate_deg,"
         "tangent_flagged,tangent_noise,tangent_bias,tangent_sampling\n";
  const auto& adequacy = plan.report.adequacy.segments;
  for (const SegmentMeasure& m : e.segments) {
    const bool known = m.segment < adequacy.size();
    out << m.segment << ',' << m.s0 << ',' << m.s1 << ',' << m.max_distance << ',' << m.max_tangent_deg << ','
        << (m.max_distance > e.tolerance ? 1 : 0) << ',' << (known ? adequacy[m.segment].estimate : 0.0)
        << ',' << (known && adequacy[m.segment].flagged ? 1 : 0) << ','
        << (known ? adequacy[m.segment].tangent_deg : 0.0) << ','
        << (known && adequacy[m.segment].tangent_flagged ? 1 : 0) << ','
        << (known ? adequacy[m.segment].tangent_noise : 0.0) << ','
        << (known ? adequacy[m.segment].tangent_bias : 0.0) << ','
        << (known ? adequacy[m.segment].tangent_sampling : 0.0) << '\n';
  }
}

}  // namespace

void dumpLayout(const std::string& folder, const Layout& layout, const LayoutEvaluation& e,
                const planner::PlanResult* plan) {
  const std::string base = folder + "/layout_" + std::to_string(layout.seed);
  io::PointSet points;
  points.points = layout.points;
  io::writePoints(points, base + "_points.xyz");
  if (layout.scan) {
    io::PointSet scan;
    scan.points = *layout.scan;
    io::writePoints(scan, base + "_scan.xyz");
  }
  writeTruth(base + "_truth.csv", layout.truth);
  {
    std::ofstream out = open(base + "_measured.csv");
    out << "x,y,z,s_true,outlier,duplicate\n";
    for (std::size_t i = 0; i < layout.points.size(); ++i)
      out << layout.points[i].x() << ',' << layout.points[i].y() << ',' << layout.points[i].z() << ','
          << layout.point_s[i] << ',' << layout.point_outlier[i] << ',' << layout.point_duplicate[i] << '\n';
  }
  if (plan) {
    writePoses(base + "_poses.csv", *plan, e);
    writeSegments(base + "_segments.csv", e, *plan);
  }
  std::ofstream out = open(base + "_info.txt");
  out << "seed " << layout.seed << ", " << toString(layout.family) << ": " << layout.parameters << "\n"
      << "truth: " << (layout.truth.closed() ? "closed" : "open") << ", length " << layout.truth.length()
      << "\n"
      << "outcome: " << toString(e.outcome) << (e.message.empty() ? "" : ": " + e.message) << "\n";
  if (plan)
    out << "planned " << (e.planned_closed ? "closed" : "open") << ", " << e.targets << " targets, "
        << e.poses << " poses, direction " << e.direction << ", tolerance " << e.tolerance << "\n";
  out << "replay with the command line: spacecurve plan " << base << "_points.xyz -o poses.csv"
      << (layout.scan ? " --surface-cloud " + base + "_scan.xyz" : std::string()) << "\n";
}

}  // namespace spacecurve::test
