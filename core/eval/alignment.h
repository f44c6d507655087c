// Alignment of an estimated trajectory onto a reference before comparing them: none, the first
// pose, SE(2) (x, y, yaw), SE(3) or Sim(3), the last three by Umeyama's least-squares method
// on the associated positions (Umeyama 1991; evo's `--align` / `--correct_scale`).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap::eval {

enum class Alignment {
  kNone,    // compare as given
  kOrigin,  // move the estimate so its first pose equals the reference's (evo --align_origin)
  kSE2,     // rotation about z and x-y translation, z untouched
  kSE3,     // rigid (Umeyama without scale)
  kSim3,    // rigid plus one scale factor on positions (Umeyama with scale)
};

// "none", "origin", "se2", "se3", "sim3".
const char* to_string(Alignment alignment);
Expected<Alignment> parse_alignment(const std::string& text);

// p_ref = scale * T_ref_est.linear() * p_est + T_ref_est.translation(); R_ref = R * R_est.
struct AlignmentResult {
  Eigen::Isometry3d T_ref_est = Eigen::Isometry3d::Identity();  // [m], rotation
  double scale = 1.0;                                           // 1 unless Sim(3)
  std::vector<std::string> warnings;
};

// Least-squares alignment of `est` onto `ref`, which must be associated (same length, k-th
// poses belong together). Errors when there are too few poses for the model (origin 1, SE(2)
// 2, SE(3) and Sim(3) 3) or all estimate positions coincide; collinear positions leave the
// rotation about the line undetermined and give a warning.
Expected<AlignmentResult> estimate_alignment(const Trajectory& ref, const Trajectory& est,
                                             Alignment alignment);

// The estimate expressed in the reference frame through `alignment`; stamps unchanged.
Trajectory apply_alignment(const Trajectory& est, const AlignmentResult& alignment);

}  // namespace agrimap::eval
