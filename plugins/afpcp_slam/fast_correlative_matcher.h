// Loop-closure matcher: branch-and-bound correlative search on precomputed multi-resolution
// max grids (Hess et al. 2016, Sec. V). Poses are T_grid_base in the submap grid's frame [m].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "correlative_matcher.h"
#include "probability_grid.h"

namespace agrimap::afpcp {

// Level k holds, at cell c, the maximum probability over the 2^k x 2^k cells [c, c + 2^k):
// an upper bound of the score of every translation a level-k candidate covers.
class PrecomputedGrids {
 public:
  // `depth` levels (k = 0 .. depth - 1) of `grid`; unknown cells count 0.
  PrecomputedGrids(const ProbabilityGrid& grid, int depth);
  int depth() const { return static_cast<int>(levels_.size()); }
  const ProbabilityGrid& grid() const { return grid_; }
  // Value of level k at cell (cx, cy) of the original grid; 0 outside.
  float value(int k, int cx, int cy) const;

 private:
  struct Level {
    int offset = 0;  // cells below 0 the level covers (2^k - 1)
    int width = 0, height = 0;
    std::vector<float> cells;
  };
  const ProbabilityGrid& grid_;
  std::vector<Level> levels_;
};

// Search window of the loop-closure matcher.
struct BranchAndBoundOptions {
  double linear_window = 2.0;    // [m] +- in x and y
  double angular_window = 0.35;  // [rad] +- in yaw
  double min_score = 0.55;       // candidates must reach this mean probability
};

// Best pose within the window whose mean level-0 probability reaches min_score
// (converged = false when none does). Exact: returns the exhaustive search's optimum.
MatchResult match_branch_and_bound(const PrecomputedGrids& grids,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                   const BranchAndBoundOptions& options);

}  // namespace agrimap::afpcp
