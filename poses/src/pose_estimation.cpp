#include "spacecurve/poses/pose_estimation.h"

#include <algorithm>
#include <cmath>

#include "spacecurve/poses/frame.h"
#include "spacecurve/poses/tangent.h"

namespace spacecurve::poses {

PoseEstimationResult estimatePosesByDifference(const std::vector<curves::CurveSample>& samples, bool closed,
                                              const NormalSource& normals) {
  PoseEstimationResult result;
  if (samples.empty()) return result;
  Points3 positions;
  positions.reserve(samples.size());
  for (const auto& sample : samples) positions.push_back(sample.p);
  const Points3 tangents = forwardDifferenceTangents(positions, closed);  // eq. (1)-(2)
  result.poses.reserve(samples.size());
  double max_correction = 0.0;
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const Frame frame = frameFromTangentAndNormal(tangents[j], normals.normalAt(positions[j]));
    max_correction = std::max(max_correction, frame.tangent_correction);
    Pose pose;
    pose.world_T_tool.linear() = frame.rotation;
    pose.world_T_tool.translation() = positions[j];
    pose.segment = samples[j].segment;
    pose.u = samples[j].u;
    pose.s = samples[j].s;
    result.poses.push_back(pose);
  }
  result.max_tangent_correction_deg = max_correction * 180.0 / M_PI;
  return result;
}

}  // namespace spacecurve::poses
