#pragma once
/// \file pose_estimation.h
/// \brief The pose sequence along a sampled curve: tangent, normal, frame for every discrete point.

#include <vector>

#include "spacecurve/curves/curve_sampler.h"
#include "spacecurve/poses/normal_source.h"
#include "spacecurve/poses/pose.h"

namespace spacecurve::poses {

/// \brief The poses and the largest tangent correction any of them needed.
struct PoseEstimationResult {
  std::vector<Pose> poses;
  double max_tangent_correction_deg = 0.0;
};

/// \brief The paper's poses: `k` by forward difference (eq. 1-2), `b` from `normals` (eq. 3 for
/// ZAxisNormal), `m = b x k` (eq. 4), `T = [k m b p]` (eq. 5), with `k` made perpendicular to `b`.
/// Empty in, empty out; one sample is an error (no difference can be formed).
PoseEstimationResult estimatePosesByDifference(const std::vector<curves::CurveSample>& samples, bool closed,
                                              const NormalSource& normals);

}  // namespace spacecurve::poses
