#include "score_field.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace agrimap::afpcp {

ScoreField::ScoreField(const ProbabilityGrid& grid, const CellBox& cells)
    : resolution_(grid.resolution()),
      origin_(grid.origin()),
      x0_(std::clamp(cells.x0, 0, grid.width())),
      y0_(std::clamp(cells.y0, 0, grid.height())),
      width_(std::max(0, std::clamp(cells.x1, 0, grid.width()) - x0_)),
      height_(std::max(0, std::clamp(cells.y1, 0, grid.height()) - y0_)),
      values_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f) {}

Eigen::Vector2i ScoreField::cell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
}

ScoreField ScoreField::probability(const ProbabilityGrid& grid) {
  ScoreField f(grid, {0, 0, grid.width(), grid.height()});
  f.outside_ = kMinProbability;
  std::size_t i = 0;
  for (int y = 0; y < f.height_; ++y) {
    for (int x = 0; x < f.width_; ++x) f.values_[i++] = grid.probability(x, y);
  }
  return f;
}

ScoreField ScoreField::likelihood(const ProbabilityGrid& grid, double sigma, double unknown_score,
                                  const CellBox* region) {
  ScoreField f(grid, region ? *region : CellBox{0, 0, grid.width(), grid.height()});
  const auto floor = static_cast<float>(unknown_score);
  f.outside_ = floor;
  if (f.empty()) return f;
  const double s = sigma > 0.0 ? sigma / f.resolution_ : 1e-9;  // [cells]
  const double cut = 4.0 * s;
  // Distances over the field's cells widened by the cut: an occupied cell farther out is
  // beyond the cut for every cell of the field, whose value is then 0 either way.
  const int m = static_cast<int>(std::ceil(std::min(cut, 1e6))) + 1;
  const int ax = std::max(0, f.x0_ - m), ay = std::max(0, f.y0_ - m);
  const int bx = std::min(grid.width(), f.x0_ + f.width_ + m);
  const int by = std::min(grid.height(), f.y0_ + f.height_ + m);
  // distanceTransform measures to the nearest zero pixel: occupied cells are 0.
  cv::Mat free(by - ay, bx - ax, CV_8UC1);
  for (int y = ay; y < by; ++y) {
    auto* row = free.ptr<std::uint8_t>(y - ay);
    for (int x = ax; x < bx; ++x) row[x - ax] = grid.raw(x, y) > 0.5f ? 0 : 255;
  }
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  std::size_t i = 0;
  for (int y = f.y0_; y < f.y0_ + f.height_; ++y) {
    const float* row = dist.ptr<float>(y - ay);
    for (int x = f.x0_; x < f.x0_ + f.width_; ++x, ++i) {
      const double d = row[x - ax];
      const float l = d > cut ? 0.0f : static_cast<float>(std::exp(-0.5 * d * d / (s * s)));
      const float p = grid.raw(x, y);
      f.values_[i] = p > 0.0f && p < 0.5f ? l : std::max(l, floor);
    }
  }
  return f;
}

double field_score(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                   const Pose2& pose) {
  return mean_cell_score(field, points, pose, [&](int x, int y) { return field.value(x, y); });
}

}  // namespace agrimap::afpcp
