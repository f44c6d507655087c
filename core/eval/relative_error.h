// Relative trajectory errors: the maize-LOAM paper's end-point error in percent of the path
// (Table 4) and the relation-based metric of Kuemmerle et al., "On measuring the accuracy of
// SLAM algorithms", Autonomous Robots 27(4), 2009 (translation and rotation parts).
//
// Relations file format (the one of Kuemmerle's published .relations files), one per line:
//   t1 t2 x y z roll pitch yaw
// t1, t2 [s] stamps of two poses; (x, y, z) [m] and (roll, pitch, yaw) [rad] the true relative
// pose T_1_2 = T_world_1^-1 T_world_2 of the body at t2 in the body frame at t1, rotation
// R = Rz(yaw) Ry(pitch) Rx(roll). Fields split on spaces, tabs or commas; '#' starts a comment.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "eval/alignment.h"
#include "eval/association.h"
#include "eval/statistics.h"
#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap::eval {

// Pairing and alignment before measuring the end-point error.
struct RelativeTrajectoryErrorOptions {
  AssociationOptions association;
  Alignment alignment = Alignment::kNone;  // kOrigin when the estimate starts at its own origin
};

// Maize paper Table 4: error = distance from the goal / path length * 100 %.
struct RelativeTrajectoryError {
  double percent = 0.0;        // [%]
  double goal_distance = 0.0;  // [m] last associated estimate position to the reference's
  double path_length = 0.0;    // [m] reference path from the first to the last associated pose
  std::size_t associated = 0;
  std::vector<std::string> warnings;
};
// Errors: association or alignment failures, or a reference path of zero length.
Expected<RelativeTrajectoryError> compute_relative_trajectory_error(
    const Trajectory& ref, const Trajectory& est,
    const RelativeTrajectoryErrorOptions& options = {});

// One true relative pose between the body poses at stamps t1 and t2.
struct Relation {
  double t1 = 0.0;                                          // [s]
  double t2 = 0.0;                                          // [s]
  Eigen::Isometry3d T_1_2 = Eigen::Isometry3d::Identity();  // [m], rotation
};

// Reads the relations format above; errors name the source and the 1-based line.
Expected<std::vector<Relation>> parse_relations(const std::string& text,
                                                const std::string& source_name);
Expected<std::vector<Relation>> read_relations(const std::string& path);
// Writes the relations format above (shortest round-trip numbers), with a header comment.
std::string format_relations(const std::vector<Relation>& relations);

// Relations along a reference: from pose 0, each next pose whose path length from the previous
// chosen pose reaches `spacing` [m] is chosen, and consecutive chosen poses form a relation.
std::vector<Relation> sample_relations(const Trajectory& ref, double spacing);

// Matching of relation stamps to estimate poses.
struct RelationErrorOptions {
  double max_diff = 0.01;  // [s] a relation's stamps must each match an estimate pose this near
};

// Kuemmerle's eps(delta) = 1/N sum (delta_ij (-) delta*_ij)^2 split into translation [m] and
// rotation [deg]: translation.rmse^2 and rotation.rmse^2 are eps_trans [m^2] and eps_rot
// [deg^2]; mean/std/max give the absolute errors the paper tabulates.
struct RelationErrorResult {
  Statistics translation;   // [m]
  Statistics rotation;      // [deg]
  std::size_t used = 0;     // relations with both ends matched
  std::size_t skipped = 0;  // relations with an unmatched end
  std::vector<std::string> warnings;
};
// Errors: empty estimate or relations, or no relation with both ends matched.
Expected<RelationErrorResult> compute_relation_error(const Trajectory& est,
                                                     const std::vector<Relation>& relations,
                                                     const RelationErrorOptions& options = {});

}  // namespace agrimap::eval
