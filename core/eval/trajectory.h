// Absolute and relative pose errors of an estimated trajectory against a reference, with evo's
// definitions (github.com/MichaelGrupp/evo, metrics.APE / metrics.RPE). The afpcp greenhouse
// paper's formulas 7b-8 are this RPE and formula 9 its mean over all frame deltas.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "eval/alignment.h"
#include "eval/association.h"
#include "eval/pairs.h"
#include "eval/statistics.h"
#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap::eval {

// Rotation angle of R, the geodesic distance to the identity, in [0, pi] [rad].
double rotation_angle(const Eigen::Matrix3d& R);

// Relative pose error of one pair, afpcp formula 7b:
// E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), Q reference and P estimated poses T_world_body.
Eigen::Isometry3d relative_pose_error(const Eigen::Isometry3d& Q_i, const Eigen::Isometry3d& Q_j,
                                      const Eigen::Isometry3d& P_i, const Eigen::Isometry3d& P_j);

// Associated reference and estimate (k-th poses belong together), the estimate aligned.
struct AlignedTrajectories {
  Trajectory ref;
  Trajectory est;  // in the reference frame after alignment
  Association association;
  AlignmentResult alignment;
  std::vector<std::string> warnings;  // of association and alignment
};
Expected<AlignedTrajectories> associate_and_align(const Trajectory& ref, const Trajectory& est,
                                                  const AssociationOptions& association,
                                                  Alignment alignment);

// How to pair and align the trajectories before computing the APE.
struct ApeOptions {
  AssociationOptions association;
  Alignment alignment = Alignment::kNone;
};

// Absolute pose error per associated pose: translation ||t_est - t_ref|| [m] and rotation
// angle of R_ref^T R_est [deg] (evo's translation_part and rotation_angle_deg).
struct ApeResult {
  Statistics translation;                  // [m]
  Statistics rotation;                     // [deg]
  std::vector<double> stamps;              // [s] reference stamp of each associated pose
  std::vector<double> translation_errors;  // [m]
  std::vector<double> rotation_errors;     // [deg]
  AlignmentResult alignment;
  std::size_t associated = 0;  // poses compared
  std::vector<std::string> warnings;
};
Expected<ApeResult> compute_ape(const Trajectory& ref, const Trajectory& est,
                                const ApeOptions& options = {});

// Unit of the RPE delta: a number of poses or a travelled path length [m].
enum class DeltaUnit { kFrames, kMetres };
const char* to_string(DeltaUnit unit);                          // "frames", "m"
Expected<DeltaUnit> parse_delta_unit(const std::string& text);  // also accepts "f", "metres"

// Pairing, alignment and pose-pair selection of the RPE (evo's --delta, --delta_unit,
// --all_pairs).
struct RpeOptions {
  AssociationOptions association;
  Alignment alignment = Alignment::kNone;
  double delta = 1.0;  // [frames] (a whole number) or [m], see delta_unit
  DeltaUnit delta_unit = DeltaUnit::kFrames;
  bool all_pairs = false;             // every start pose instead of consecutive pairs (see pairs.h)
  double rel_tolerance = 0.1;         // all-pairs path match within rel_tolerance * delta (evo)
  bool pairs_from_reference = false;  // pick pairs on the reference path (evo's default: est)
};

// Relative pose error per pose pair (i, j): translation ||trans(E)|| [m] and rotation angle of
// E [deg], E from formula 7b; translation.rmse is afpcp formula 8.
struct RpeResult {
  Statistics translation;                  // [m]
  Statistics rotation;                     // [deg]
  std::vector<IndexPair> pairs;            // indices into the associated pose lists
  std::vector<double> stamps;              // [s] reference stamp of each pair's second pose
  std::vector<double> translation_errors;  // [m]
  std::vector<double> rotation_errors;     // [deg]
  AlignmentResult alignment;
  std::size_t associated = 0;
  std::vector<std::string> warnings;
};
// Errors: bad delta (frames not a positive whole number, metres not > 0), association or
// alignment failure, or no pair at that delta.
Expected<RpeResult> compute_rpe(const Trajectory& ref, const Trajectory& est,
                                const RpeOptions& options = {});

// afpcp formula 9: the mean over frame deltas dt = 1 .. n-1 of the all-pairs translation RMSE
// of formula 8 (dt = n has no pair, so it is left out). O(n^2) pose products.
struct RpeAverageResult {
  double rmse = 0.0;                   // [m]
  std::vector<double> rmse_per_delta;  // [m], entry k is dt = k + 1
  std::size_t associated = 0;
  std::vector<std::string> warnings;
};
Expected<RpeAverageResult> compute_rpe_average(const Trajectory& ref, const Trajectory& est,
                                               const ApeOptions& options = {});

}  // namespace agrimap::eval
