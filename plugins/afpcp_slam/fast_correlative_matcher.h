// Loop-closure matcher: branch-and-bound correlative search on precomputed multi-resolution
// max grids (Hess et al. 2016, Sec. V). Poses are T_grid_base in the submap grid's frame [m].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "correlative_matcher.h"
#include "probability_grid.h"
#include "score_field.h"

namespace agrimap::afpcp {

// Level k holds, at cell c, the maximum score over the 2^k x 2^k cells [c, c + 2^k):
// an upper bound of the score of every translation a level-k candidate covers.
class PrecomputedGrids {
 public:
  // `depth` levels (k = 0 .. depth - 1) of the probability scores of `grid` (unknown cells
  // kMinProbability, as in the exhaustive search and the Ceres matcher).
  PrecomputedGrids(const ProbabilityGrid& grid, int depth);
  // `depth` levels of any score field.
  PrecomputedGrids(ScoreField field, int depth);
  int depth() const { return static_cast<int>(levels_.size()); }
  const ScoreField& field() const { return field_; }
  // Value of level k at cell (cx, cy) of the original grid; the field's outside value beyond.
  float value(int k, int cx, int cy) const;

 private:
  struct Level {
    int offset = 0;  // cells below 0 the level covers (2^k - 1)
    int width = 0, height = 0;
    std::vector<float> cells;
  };
  ScoreField field_;
  std::vector<Level> levels_;
};

// Search window of the branch-and-bound matcher, and the prior around `initial`.
struct BranchAndBoundOptions {
  double linear_window = 2.0;     // [m] +- in x and y
  double angular_window = 0.35;   // [rad] +- in yaw
  double min_score = 0.55;        // candidates must reach this (penalised) mean score
  double translation_cost = 0.0;  // [1/m] as in CorrelativeOptions
  double rotation_cost = 0.0;     // [1/rad]
};

// Best pose within the window by mean level-0 score * exp(-(|t| c_t + |yaw| c_r)^2), the
// exhaustive search's criterion; converged = false when none reaches min_score. Exact: the
// bound of a candidate is its level's max score times the penalty of its nearest offset.
MatchResult match_branch_and_bound(const PrecomputedGrids& grids,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                   const BranchAndBoundOptions& options);

}  // namespace agrimap::afpcp
