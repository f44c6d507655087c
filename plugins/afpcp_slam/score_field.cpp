#include "score_field.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace agrimap::afpcp {

ScoreField::ScoreField(const ProbabilityGrid& grid)
    : resolution_(grid.resolution()),
      origin_(grid.origin()),
      width_(grid.width()),
      height_(grid.height()),
      values_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f) {}

Eigen::Vector2i ScoreField::cell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
}

ScoreField ScoreField::probability(const ProbabilityGrid& grid) {
  ScoreField f(grid);
  f.outside_ = kMinProbability;
  std::size_t i = 0;
  for (int y = 0; y < f.height_; ++y) {
    for (int x = 0; x < f.width_; ++x) f.values_[i++] = grid.probability(x, y);
  }
  return f;
}

ScoreField ScoreField::likelihood(const ProbabilityGrid& grid, double sigma, double unknown_score) {
  ScoreField f(grid);
  const auto floor = static_cast<float>(unknown_score);
  f.outside_ = floor;
  if (f.empty()) return f;
  // distanceTransform measures to the nearest zero pixel: occupied cells are 0.
  cv::Mat free(f.height_, f.width_, CV_8UC1);
  for (int y = 0; y < f.height_; ++y) {
    auto* row = free.ptr<std::uint8_t>(y);
    for (int x = 0; x < f.width_; ++x) row[x] = grid.raw(x, y) > 0.5f ? 0 : 255;
  }
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const double s = sigma > 0.0 ? sigma / f.resolution_ : 1e-9;  // [cells]
  const double cut = 4.0 * s;
  std::size_t i = 0;
  for (int y = 0; y < f.height_; ++y) {
    const float* row = dist.ptr<float>(y);
    for (int x = 0; x < f.width_; ++x, ++i) {
      const double d = row[x];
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
