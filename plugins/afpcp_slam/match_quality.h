// How sure local SLAM is of each scan-to-submap match (issue 21), and the stretches of the
// trajectory an operator should look at. A scan-only match has no odometry to fall back on,
// so a wrong match is only visible in the scores: a pose elsewhere in the search window that
// scores as well (a small or negative margin: a corridor, a repeated room) or a pose that
// sends the scan's beams through the submap's walls.
#pragma once

#include <string>
#include <vector>

#include "fast_correlative_matcher.h"
#include "model/trajectory.h"
#include "probability_grid.h"
#include "score_field.h"

namespace agrimap::afpcp {

// Quality of one match, measured at the pose local SLAM kept.
struct MatchQuality {
  bool measured = false;        // only branch-and-bound matches are measured
  double score = 0.0;           // mean score of the match points at the pose, [0, 1]
  double runner_up = 0.0;       // the best pose's score outside 0.3 m / 10 deg of it
  double margin = 0.0;          // score - runner_up; negative: a pose elsewhere scores higher
  double conflict_share = 0.0;  // of the scan's beams crossing the submap's walls at the pose
  bool has_runner_up = false;   // the second search found a pose
  Pose2 runner_up_pose;         // T_grid_base of that pose (branch-and-bound lattice)
};

// Measures `pose` (T_grid_base) of `points` on `scores` against the best pose the exact
// branch-and-bound search finds in `window` around `predicted` outside 0.3 m / 10 deg of it;
// `conflict_share` is the beam-conflict share at `pose` (free_space.h).
MatchQuality measure_match_quality(const PrecomputedGrids& grids, const ScoreField& scores,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& pose,
                                   const Pose2& predicted, const BranchAndBoundOptions& window,
                                   double conflict_share);

// When a match counts as doubtful.
struct DoubtOptions {
  double min_margin = 0.02;         // margins below this are doubtful
  double max_conflict_share = 0.4;  // shares above this are doubtful
};

bool is_doubtful(const MatchQuality& q, const DoubtOptions& o);

// Consecutive doubtful nodes [first, last] (node indices) and their worst figures.
struct DoubtfulStretch {
  int first = 0, last = 0;
  double min_margin = 0.0;
  double max_conflict_share = 0.0;
};

std::vector<DoubtfulStretch> doubtful_stretches(const std::vector<MatchQuality>& nodes,
                                                const DoubtOptions& o);

// One Log line: "doubtful trajectory: nodes 120-124 (t 812.3-830.1 s), margin -0.08, 41 % of
// the beams through walls"; `stamps` are the nodes' stamps [s].
std::string describe(const DoubtfulStretch& s, const std::vector<double>& stamps);

}  // namespace agrimap::afpcp
