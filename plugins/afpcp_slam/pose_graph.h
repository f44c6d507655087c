// Global SLAM over local SLAM's output (Hess et al. 2016, Sec. V): a pose graph of submaps and
// nodes with intra-submap constraints from local SLAM, loop closures found by branch and bound
// on finished submaps, and a sparse pose adjustment solved with Ceres (Huber loss on loop
// closures). Poses are T_map_base / T_map_submap [m, rad] in the optimised map frame.
#pragma once

#include <string>
#include <vector>

#include "ceres_matcher.h"
#include "fast_correlative_matcher.h"
#include "local_slam.h"
#include "model/occupancy_grid.h"
#include "model/pose_graph_2d.h"
#include "pipeline/context.h"

namespace agrimap::afpcp {

// A relative pose T_submap_node measured by local SLAM or a loop closure.
struct Constraint {
  int submap = 0, node = 0;
  Pose2 relative;       // T_submap_node
  bool loop = false;    // from loop closure (robust loss)
  double score = 0.0;   // matcher score of a loop closure
  bool manual = false;  // an operator's closure (manual_closure.h): loop, but no robust loss
};

// Parameters of global SLAM (config.cpp declares them; these initialisers are the defaults).
struct GlobalSlamOptions {
  bool loop_closure = true;
  BranchAndBoundOptions search;
  // Ceres refinement of each loop closure: the occupied-space term only, no prior pulls the
  // match (weights and iterations otherwise those of local SLAM's matcher).
  CeresMatchOptions refine = [] {
    CeresMatchOptions o;
    o.translation_weight = 0.0;
    o.rotation_weight = 0.0;
    return o;
  }();
  double max_distance = 8.0;          // [m] node to submap origin for a search
  int branch_depth = 7;               // levels of the precomputed max grids
  int node_stride = 3;                // only every n-th node is matched against finished submaps
  int rounds = 1;                     // search, optimise, search again from the optimised poses ...
  double translation_weight = 100.0;  // [1/m]
  double rotation_weight = 100.0;     // [1/rad]
  double huber_scale = 1.0;
  int iterations = 50;
  DoubtOptions doubt;  // which nodes' matches are doubtful (match_quality.h)
  // Issue 21: after the loop rounds, each doubtful node is matched again against the scans of
  // its rematch_neighbours nodes before and after it at their optimised poses (its own scan,
  // which the submaps hold at the doubtful pose, left out), and a confident result replaces
  // its local constraints. Off: false.
  bool rematch_doubtful = false;
  int rematch_neighbours = 5;
  double rematch_sigma = 0.05;  // [m] likelihood field (the same key as local SLAM's)
  // Issue 21: score loop closures on each finished submap's likelihood field (sigma
  // rematch_sigma, as local SLAM's) instead of its probabilities; search.min_score then is a
  // mean likelihood. Large halls seen by sparse 1 deg beams never reach a mean probability of
  // 0.55 (Acapulco and Edmonton: no loop closure at all).
  bool loop_likelihood = false;
  BranchAndBoundOptions rematch_window{1.5, 45.0 * kDegree, 0.0};
  // Issue 19: the search window of a manual loop closure around the operator's guess.
  BranchAndBoundOptions manual_window{1.0, 20.0 * kDegree, 0.0};
};

// The optimised graph and the solver's status.
struct PoseGraphResult {
  std::vector<Pose2> node_poses;    // T_map_base per node
  std::vector<Pose2> submap_poses;  // T_map_submap per submap
  std::vector<Constraint> constraints;
  int loop_closures = 0;
  int rematched = 0;                       // doubtful nodes whose match was replaced
  int manual_closures = 0;                 // operator closures in `constraints`
  std::vector<Constraint> rejected;        // automatic closures found but rejected by the operator
  std::vector<std::string> edit_problems;  // corrections that found no pose
  bool converged = false;
  double initial_cost = 0.0, final_cost = 0.0;
  std::vector<std::string> warnings;
};

// Builds and solves the graph; reports progress and honours cancel through `ctx`. Without
// loop closure (or with none found) the poses are local SLAM's.
// `edits` (may be null): the operator's corrections (manual_closure.h).
PoseGraphResult optimize_pose_graph(const LocalSlamState& state, const GlobalSlamOptions& options,
                                    pipeline::Context& ctx, const PoseGraphEdits* edits = nullptr);

// Every frame's pose in the map frame: its last node's correction applied to its local pose.
Trajectory assemble_trajectory(const LocalSlamState& state, const PoseGraphResult& graph);

// The final map's grid and update model. The submaps' 0.55 / 0.49 suit matching, but a cell
// needs ~34 misses to fall below Nav2's free threshold (0.196) at 0.49, more than the motion
// filter gives an aisle: the exported map would be grey. The final map therefore has its own,
// stronger update model.
struct MapOptions {
  double resolution = 0.05;       // [m/cell]
  double hit_probability = 0.7;   // one hit makes a cell occupied under Nav2's 0.65
  double miss_probability = 0.4;  // four misses make it free under Nav2's 0.196
};

// All node scans re-inserted at their optimised poses into one grid.
OccupancyGrid assemble_map(const LocalSlamState& state, const PoseGraphResult& graph,
                           const MapOptions& options, pipeline::Context& ctx);

std::size_t product_bytes(const PoseGraphResult& graph);

}  // namespace agrimap::afpcp
