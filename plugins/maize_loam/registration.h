// Stalk association and motion estimation (Sec. 2.5.2): point-to-line voting with a distance
// gate, then point-to-line least squares (formula 7) with Ceres (EigenQuaternionManifold,
// Levenberg-Marquardt, Huber loss). Vertical stalks fix x, y and yaw only, so a ground term
// (current ground points to the reference's slice planes) fixes z, roll and pitch.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry_fit.h"
#include "ground_filter.h"
#include "prior_stretch.h"

namespace agrimap::maize {

// One stalk of a sweep: its line and inlier points, in that sweep's level frame.
struct StalkFeature {
  Line line;
  std::vector<Eigen::Vector3d> points;  // [m]
  int id = -1;                          // instance id kept across frames (tracking)
  std::uint32_t plant = 0;              // majority ground-truth plant id, 0 when unknown
};

struct AssociationOptions {
  double gate = 0.12;           // [m] a point farther than this from every line casts no vote
  double min_vote_share = 0.5;  // share of a stalk's points that must vote for one line
};

// For each feature of `cur` (points moved by T_ref_cur into the reference frame), the index of
// the reference line most of its points are nearest to within the gate, or -1.
std::vector<int> associate(const std::vector<StalkFeature>& cur, const Eigen::Isometry3d& T_ref_cur,
                           const std::vector<Line>& ref, const AssociationOptions& o);

struct RegistrationOptions {
  double huber = 0.1;           // [m] Huber loss scale of both terms
  int max_iterations = 15;      // LM iterations
  double ground_weight = 20.0;  // ground point-to-plane residual weight (stalk points: 1)
  double tilt_weight = 50.0;    // [1/rad] roll and pitch change from the prior
  int ground_samples = 200;     // ground points used per sweep (evenly picked)
  double max_turn = 0.0523599;  // [rad] turning more per sweep (3 deg) keeps the prior; 0 never
  int min_matches = 3;          // fewer matched stalks: the prior is kept
  double max_correction = 0.1;  // [m] a solution farther from the prior is refused
  double max_rotation = 0.035;  // [rad] likewise in rotation (2 deg)
};

struct RegistrationResult {
  Eigen::Isometry3d T_ref_cur = Eigen::Isometry3d::Identity();
  bool converged = false;
  bool used_prior = false;  // too few matches or a refused jump: T_ref_cur is the prior
  PriorReason prior_reason = PriorReason::kNone;  // why, when used_prior
  int iterations = 0;
  int matches = 0;
  double cost = 0.0;
  std::vector<std::string> warnings;
};

// The reference ground: slice planes of a sweep and where that sweep's level frame lies in the
// reference frame.
struct RefGround {
  const GroundResult* ground = nullptr;
  Eigen::Isometry3d T_ref_sweep = Eigen::Isometry3d::Identity();
};

// Estimates T_ref_cur from the matched stalks (match[i] indexes `ref`) and the ground points of
// the current sweep, starting from `prior`.
RegistrationResult register_stalks(const std::vector<StalkFeature>& cur,
                                   const std::vector<int>& match, const std::vector<Line>& ref,
                                   const std::vector<Eigen::Vector3d>& ground_points,
                                   const RefGround& ref_ground, const Eigen::Isometry3d& prior,
                                   const RegistrationOptions& o);

}  // namespace agrimap::maize
