// What the scan matchers score a point by, cell by cell, on a submap's lattice.
//
// Cartographer scores a point by the probability of its cell: right for submaps built from
// many scans, where free space has fallen to ~0.1 and walls have risen to ~0.9. Scan-only
// logs that keep one scan per 0.5-1 m (the CARMEN benchmark logs) give a young submap one
// update per cell: walls 0.55, free space 0.49. There the probability score measures how
// much of a scan falls into *observed* space and the search pulls scans back into the
// mapped area. The likelihood field of Olson's real-time correlative scan matching
// (Olson 2009, Sec. III-B) scores the distance to the nearest occupied cell instead, so free
// and unknown space both score nothing. The distance transform is OpenCV's.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "probability_grid.h"

namespace agrimap::afpcp {

// Cells [x0, x1) x [y0, y1) of a grid.
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class ScoreField {
 public:
  // Probability scores: the cell's probability, unknown and outside cells kMinProbability.
  static ScoreField probability(const ProbabilityGrid& grid);
  // Likelihood field: exp(-d^2 / (2 sigma^2)) of the distance d [m] from the cell's centre to
  // the nearest cell with probability above 0.5 (0 beyond 4 sigma), but at least
  // `unknown_score` in cells not known to be free (probability 0.5 or above, or unknown). A
  // point that falls into space the submap has seen through then scores less than one that
  // falls into space not seen yet: this is what stops a scan being pulled back into the
  // mapped area when its new part has nothing to match.
  // With `region`, only the grid's cells inside it are computed (a scan-to-submap search
  // reads no others) and the rest read as the outside value; the distances are measured over
  // the region widened by the 4 sigma cut, so the values inside it are those of the whole field.
  static ScoreField likelihood(const ProbabilityGrid& grid, double sigma,
                               double unknown_score = 0.0, const CellBox* region = nullptr);

  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  // The cells that hold values, in the grid's cell coordinates (the whole grid unless the
  // field was built over a region), and their count along x and y.
  CellBox cells() const { return {x0_, y0_, x0_ + width_, y0_ + height_}; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const;
  float outside() const { return outside_; }
  float value(int cx, int cy) const {
    const int x = cx - x0_, y = cy - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return outside_;
    return values_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(x)];
  }

 private:
  ScoreField(const ProbabilityGrid& grid, const CellBox& cells);
  double resolution_;
  Eigen::Vector2d origin_;
  int x0_, y0_, width_, height_;
  float outside_ = 0.0f;
  std::vector<float> values_;
};

// Mean of score(cell) over the cells `points` (base frame) fall into at `pose` (T_grid_base);
// `grid` gives cell(p). 0 without points.
template <typename Grid, typename Score>
double mean_cell_score(const Grid& grid, const std::vector<Eigen::Vector2d>& points,
                       const Pose2& pose, Score score) {
  if (points.empty()) return 0.0;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  double sum = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2i cell =
        grid.cell({pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()});
    sum += score(cell.x(), cell.y());
  }
  return sum / static_cast<double>(points.size());
}

// Mean score of `points` (base frame) at `pose` (T_grid_base), nearest cell.
double field_score(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                   const Pose2& pose);

}  // namespace agrimap::afpcp
