// Loop-closure matcher: branch-and-bound correlative search on precomputed multi-resolution
// max grids (Hess et al. 2016, Sec. V). Poses are T_grid_base in the submap grid's frame [m].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "correlative_matcher.h"
#include "probability_grid.h"
#include "score_field.h"

namespace agrimap::afpcp {

// Search window of the branch-and-bound matcher, and the prior around `initial`.
struct BranchAndBoundOptions {
  double linear_window = 2.0;              // [m] +- in x and y
  double angular_window = 20.0 * kDegree;  // [rad] +- in yaw
  double min_score = 0.55;                 // candidates must reach this (penalised) mean score
  double translation_cost = 0.0;           // [1/m] as in CorrelativeOptions
  double rotation_cost = 0.0;              // [1/rad]
};

// Level k holds, at cell c, the maximum score over the 2^k x 2^k cells [c, c + 2^k):
// an upper bound of the score of every translation a level-k candidate covers. The levels
// may cover only a region of the field: local SLAM builds them for every scan, and on a
// large outdoor submap allocating and filling levels over the whole submap was what its time
// went to (Freiburg campus: about 60 % of it).
class PrecomputedGrids {
 public:
  // `depth` levels (k = 0 .. depth - 1) of the probability scores of `grid` (unknown cells
  // kMinProbability, as in the exhaustive search and the Ceres matcher).
  PrecomputedGrids(const ProbabilityGrid& grid, int depth);
  // `depth` levels of any score field, over the whole field or only over `region` (cells
  // outside it read as the field's outside value).
  PrecomputedGrids(const ScoreField& field, int depth);
  PrecomputedGrids(const ScoreField& field, int depth, const CellBox& region);
  PrecomputedGrids() = default;  // no levels
  // Rebuilds the levels in place, reusing their storage: local SLAM keeps one set per thread,
  // as fresh storage for every scan cost as much as filling it (page faults).
  void assign(const ScoreField& field, int depth, const CellBox& region);
  int depth() const { return static_cast<int>(levels_.size()); }
  bool empty() const { return field_empty_; }  // the field had no cells
  double resolution() const { return resolution_; }
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const;  // of the field's lattice
  // Value of level k at cell (cx, cy) of the field; the outside value beyond the region.
  float value(int k, int cx, int cy) const {
    const Level& l = levels_[static_cast<std::size_t>(k)];
    const int x = cx - x0_ + l.offset, y = cy - y0_ + l.offset;
    if (x < 0 || y < 0 || x >= l.width || y >= l.height) return outside_;
    return l.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                   static_cast<std::size_t>(x)];
  }
  // Sum of level k over `cells` shifted by (dx, dy): the search's inner loop.
  double sum(int k, const std::vector<Eigen::Vector2i>& cells, int dx, int dy) const;

 private:
  struct Level {
    int offset = 0;  // cells below the region's corner the level covers (2^k - 1)
    int width = 0, height = 0;
    std::vector<float> cells;
  };
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // [m] of the field's cell (0, 0)
  int x0_ = 0, y0_ = 0;                               // the region's corner [cells]
  float outside_ = 0.0f;
  bool field_empty_ = true;
  std::vector<Level> levels_;
  std::vector<float> rows_;  // scratch of assign()
};

// The field cells match_branch_and_bound(grids of `depth` levels, points, initial, options)
// can read: build the grids over this region and the search is the same as over the field.
// The same for a field still to be built from `grid` (same cell lattice).
CellBox search_region(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& initial, const BranchAndBoundOptions& options, int depth);
CellBox search_region(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& initial, const BranchAndBoundOptions& options, int depth);

// Neighbourhoods a search must not return: the poses within `radius` [m] and `angle` [rad]
// of any of `poses`. Local SLAM asks for the best pose elsewhere when the first one sends the
// scan's beams through the submap's walls.
struct Exclusion {
  std::vector<Pose2> poses;
  double radius = 0.3;  // [m]
  double angle = 0.17;  // [rad]
};

// Best pose within the window by mean level-0 score * exp(-(|t| c_t + |yaw| c_r)^2), the
// exhaustive search's criterion; converged = false when none reaches min_score. Exact: the
// bound of a candidate is its level's max score times the penalty of its nearest offset.
// With `excluded`, the best pose outside those neighbourhoods (still exact: an excluded
// candidate is skipped only where it would have won, bounds are unchanged).
MatchResult match_branch_and_bound(const PrecomputedGrids& grids,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                   const BranchAndBoundOptions& options,
                                   const Exclusion* excluded = nullptr);

}  // namespace agrimap::afpcp
