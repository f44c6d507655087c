// Local SLAM, Cartographer-style (Hess et al. 2016, Sec. IV): scans are matched against the
// older of two active probability-grid submaps (real-time correlative search, then the Ceres
// matcher), the odometry motion is the prediction, and a motion filter decides which scans
// are inserted. The state is an immutable value: add_scan() returns the next one, sharing
// every finished submap and scan with the previous state.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ceres_matcher.h"
#include "correlative_matcher.h"
#include "deskew.h"
#include "match_quality.h"
#include "model/laser_scan.h"
#include "probability_grid.h"

namespace agrimap::afpcp {

// A submap: its grid in the local SLAM frame and the pose of its first scan there.
struct Submap {
  Pose2 local_pose;  // T_local_submap [m, rad]
  ProbabilityGrid grid;
  int insertions = 0;
  bool finished = false;  // no further insertions
};

// An inserted scan (a pose-graph node).
struct Node {
  double stamp = 0.0;                                                // [s]
  Pose2 local_pose;                                                  // T_local_base
  std::shared_ptr<const RangeData> range_data;                       // in the base frame
  std::shared_ptr<const std::vector<Eigen::Vector2d>> match_points;  // sparser, base frame
  std::vector<int> submaps;  // indices of the submaps it went into
  MatchQuality quality;      // of its scan-to-submap match (not measured for the first)
  bool kept_out = false;     // its returns were kept out of the submaps (keep_out_score)
};

// The pose of every frame, with the last node at or before it.
struct FramePose {
  double stamp = 0.0;  // [s]
  Pose2 local_pose;    // T_local_base
  int node = -1;       // index into nodes, -1 before the first
};

struct LocalSlamState;

// Issue 21: a second hypothesis followed after a doubtful match (local_slam_branch.cpp): local
// SLAM as it would go on had that frame been matched at its runner-up pose, and both
// hypotheses' match scores since then.
struct LocalSlamBranch {
  std::shared_ptr<const LocalSlamState> state;  // the runner-up's local SLAM
  int frame = -1;                               // the doubtful frame
  int left = 0;                                 // frames still to compare
  int compared = 0;                             // frames compared so far
  double kept_score = 0.0, other_score = 0.0;   // sums of the match scores since the frame
};

// Everything local SLAM knows after a frame.
struct LocalSlamState {
  std::vector<std::shared_ptr<const Submap>> submaps;  // all, in creation order
  std::vector<int> active;                             // at most two, oldest first
  std::vector<Node> nodes;
  std::vector<FramePose> frames;
  std::optional<Pose2> last_odometry;             // T_odom_base at the previous frame
  double last_insert_stamp = 0.0;                 // [s]
  Pose2 last_insert_pose;                         // T_local_base of the last node
  double last_score = 0.0;                        // of the last match
  bool last_doubtful = false;                     // the last match was doubtful (options.doubt)
  std::shared_ptr<const LocalSlamBranch> branch;  // the runner-up followed, if any
  int branches_followed = 0;                      // runner-ups followed so far
  int branches_taken = 0;                         // of them, the ones that replaced the first
};

// The step's memory estimate: the active grids plus the scan list (finished submaps are
// shared between frames and counted once by the cache's owner).
std::size_t product_bytes(const std::shared_ptr<const LocalSlamState>& state);

// What the scan matchers score a point by: the cell's probability (Cartographer), or the
// submap's likelihood field of the distance to the nearest occupied cell (Olson,
// score_field.h), for logs that keep only a scan every 0.5-1 m.
enum class MatchScore { kProbability, kLikelihood };

// A test hook (issue 21): the match of frame `scan` is moved by `distance` [m] forward and
// `angle` [rad] in the base frame before local SLAM goes on from it, as a wrong match would.
struct PlantedFailure {
  int scan = -1;  // frame index; -1: none
  double distance = 0.5;
  double angle = 10.0 * kDegree;
};

// Parameters of local SLAM (config.cpp declares them; these initialisers are the defaults).
struct LocalSlamOptions {
  double resolution = 0.05;                  // [m/cell]
  double voxel_size = 0.025;                 // [m]
  double range_min = 0.2, range_max = 15.0;  // [m] beams outside are no return
  double missing_data_ray_length = 5.0;      // [m]
  double hit_probability = 0.55, miss_probability = 0.49;
  int scans_per_submap = 35;
  bool use_odometry = true;
  bool online_correlative = true;
  bool correlative_branch_and_bound = false;  // search the window by branch and bound
  MatchScore match_score = MatchScore::kProbability;
  double likelihood_sigma = 0.05;   // [m]
  double likelihood_unknown = 0.3;  // score of a point in a cell not known to be free
  // Branch and bound only: when more than conflict_share of the matched scan's beams cross
  // occupied cells of the submap (free_space.h), up to conflict_alternatives other poses are
  // searched and the best score * (1 - share) is kept; a share of 1 or more turns it off.
  double conflict_share = 0.4;
  int conflict_alternatives = 2;
  CorrelativeOptions correlative;
  CeresMatchOptions ceres;
  double motion_filter_distance = 0.2;         // [m]
  double motion_filter_angle = 1.0 * kDegree;  // [rad]
  double motion_filter_time = 5.0;             // [s]
  PlantedFailure plant;
  // Issue 21: without odometry, a doubtful match's motion is not repeated as the next
  // prediction (constant velocity would spin a wrong turn on: fhw node 58, 68 deg off, then
  // 120-175 deg per step); the next scan is predicted at the doubtful pose instead.
  bool doubtful_hold = false;
  // Issue 21: after a doubtful match, also follow local SLAM from the match's runner-up pose
  // for this many frames and take the runner-up when it matched those frames better (mean
  // match score higher by more than doubt.min_margin); 0: off.
  int branch_frames = 0;
  // Issue 21: a doubtful match scoring under this share of the median score of the last 20
  // nodes keeps its scan's returns out of the submaps (the node and its pose stay); never two
  // scans in a row. A scan that fits nowhere (edmonton node 239: 0.45 against ~0.88) would
  // otherwise put what it sees into the submap at a wrong angle, and the next scans, seeing
  // mostly that, inherit it. 0: off.
  double keep_out_score = 0.0;
  DoubtOptions doubt;  // the same keys as global SLAM's
};

// What happened to the second hypothesis in this frame.
enum class BranchEvent { kNone, kStarted, kKeptFirst, kTookRunnerUp };

// What add_scan did.
struct LocalSlamUpdate {
  std::shared_ptr<const LocalSlamState> state;
  Pose2 pose;                  // T_local_base of this scan
  bool inserted = false;       // the motion filter let it into the submaps
  bool kept_out = false;       // inserted as a node, its returns kept out (keep_out_score)
  double recent_median = 0.0;  // the median score it was compared with (when kept out)
  bool matched = false;        // matched against a submap
  MatchResult match;           // of the Ceres matcher
  bool odometry_used = false;
  double conflict_share = 0.0;     // beams of the first branch-and-bound match crossing walls
  bool conflict_replaced = false;  // the beam-conflict check kept another pose
  MatchQuality quality;            // of the pose kept (branch and bound only)
  bool planted = false;            // options.plant moved this match
  BranchEvent branch = BranchEvent::kNone;
  LocalSlamBranch decided;  // kKeptFirst / kTookRunnerUp: the comparison (state left empty)
  std::vector<Eigen::Vector2d> returns_local;  // this scan's returns in the local frame [m]
};

// Beams with ranges in [range_min, range_max] become returns (voxel-filtered), others free
// rays of missing_data_ray_length; points in the scan frame = base frame [m].
RangeData range_data_from_scan(const LaserScan& scan, const LocalSlamOptions& options);

// Voxel filter: one point per cell of `size` [m] (the first seen); size <= 0 keeps all.
std::vector<Eigen::Vector2d> voxel_filter(const std::vector<Eigen::Vector2d>& points, double size);

// One frame of local SLAM; `previous` may be null (first frame). `odometry` T_odom_base
// samples around the scan (may be empty). With options.branch_frames, a doubtful match also
// starts (or a running one advances) the runner-up hypothesis (local_slam_branch.cpp).
LocalSlamUpdate add_scan(const std::shared_ptr<const LocalSlamState>& previous,
                         const LaserScan& scan, const OdometryTrack& odometry,
                         const LocalSlamOptions& options);

// The same without the second hypothesis (what add_scan runs for each hypothesis). When
// `runner_up` is given and the match is doubtful with a runner-up pose, it receives the update
// local SLAM makes when the scan is put at that pose instead (the same prediction and scan).
LocalSlamUpdate add_single_scan(const std::shared_ptr<const LocalSlamState>& previous,
                                const LaserScan& scan, const OdometryTrack& odometry,
                                const LocalSlamOptions& options,
                                std::optional<LocalSlamUpdate>* runner_up = nullptr);

}  // namespace agrimap::afpcp
