#include "probability_grid.h"

#include <algorithm>
#include <cmath>

#include "geometry2d.h"

namespace agrimap::afpcp {
namespace {

constexpr double kGrowMargin = 2.0;  // [m] extra room added on every growth

float odds_update(float p, float p_update) {
  const float odds = p / (1.0f - p) * (p_update / (1.0f - p_update));
  return std::clamp(odds / (1.0f + odds), kMinProbability, kMaxProbability);
}

}  // namespace

Eigen::Vector2i ProbabilityGrid::cell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
}

void ProbabilityGrid::grow_to(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  if (!empty()) {
    const Eigen::Vector2d top = origin_ + resolution_ * Eigen::Vector2d(width_, height_);
    if (lo.x() >= origin_.x() && lo.y() >= origin_.y() && hi.x() < top.x() && hi.y() < top.y()) {
      return;
    }
  }
  Eigen::Vector2d new_lo = lo.array() - kGrowMargin, new_hi = hi.array() + kGrowMargin;
  if (!empty()) {
    new_lo = new_lo.cwiseMin(origin_);
    new_hi = new_hi.cwiseMax(origin_ + resolution_ * Eigen::Vector2d(width_, height_));
  }
  // Cell corners on the frame's lattice k * resolution: every grid in a frame (the submaps, the
  // final map) quantises space the same way, so the half-cell bias of a wall's hit cells
  // does not depend on where the first scan happened to reach.
  const Eigen::Vector2d o = (new_lo / resolution_).array().floor() * resolution_;
  const Eigen::Vector2d shift = ((origin_ - o) / resolution_).array().round();
  const int w = static_cast<int>(std::ceil((new_hi.x() - o.x()) / resolution_));
  const int h = static_cast<int>(std::ceil((new_hi.y() - o.y()) / resolution_));
  std::vector<float> cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f);
  std::vector<std::uint32_t> touched(cells.size(), 0);
  const int dx = static_cast<int>(shift.x()), dy = static_cast<int>(shift.y());
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t to = static_cast<std::size_t>(y + dy) * static_cast<std::size_t>(w) +
                             static_cast<std::size_t>(x + dx);
      cells[to] = cells_[index(x, y)];
      touched[to] = touched_[index(x, y)];
    }
  }
  origin_ = o, width_ = w, height_ = h;
  cells_ = std::move(cells);
  touched_ = std::move(touched);
}

void ProbabilityGrid::update(int cx, int cy, float p_update, std::uint32_t token) {
  if (!contains(cx, cy)) return;
  const std::size_t i = index(cx, cy);
  if (touched_[i] == token) return;
  touched_[i] = token;
  cells_[i] = cells_[i] > 0.0f ? odds_update(cells_[i], p_update)
                               : std::clamp(p_update, kMinProbability, kMaxProbability);
}

void ProbabilityGrid::insert(const RangeData& scan, const Pose2& pose, double hit_probability,
                             double miss_probability) {
  const Eigen::Vector2d start(pose.x, pose.y);
  Eigen::Vector2d lo = start, hi = start;
  std::vector<Eigen::Vector2d> hits, ends;
  hits.reserve(scan.returns.size());
  for (const auto& p : scan.returns) hits.push_back(transform(pose, p));
  for (const auto& p : scan.misses) ends.push_back(transform(pose, p));
  for (const auto* v : {&hits, &ends}) {
    for (const auto& p : *v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  grow_to(lo, hi);
  const std::uint32_t token = ++token_;
  const auto hit = static_cast<float>(hit_probability);
  const auto miss = static_cast<float>(miss_probability);
  for (const auto& p : hits) {
    const Eigen::Vector2i c = cell(p);
    update(c.x(), c.y(), hit, token);
  }
  // Free space: sample each ray at a third of a cell, excluding its end cell for returns.
  auto ray = [&](const Eigen::Vector2d& end, bool include_end) {
    const Eigen::Vector2i end_cell = cell(end);
    const double len = (end - start).norm();
    const int n = static_cast<int>(std::ceil(len / (resolution_ / 3.0)));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2i c = cell(start + (end - start) * (static_cast<double>(k) / n));
      if (!include_end && c == end_cell) continue;
      update(c.x(), c.y(), miss, token);
    }
    if (include_end) update(end_cell.x(), end_cell.y(), miss, token);
  };
  for (const auto& p : hits) ray(p, false);
  for (const auto& p : ends) ray(p, true);
}

OccupancyGrid ProbabilityGrid::to_occupancy_grid(const std::string& frame_id, double stamp) const {
  GridGeometry g;
  g.width = width_;
  g.height = height_;
  g.resolution = resolution_;
  g.origin = Pose2{origin_.x(), origin_.y(), 0.0};
  OccupancyGrid out = OccupancyGrid::make(g);
  out.frame_id = frame_id;
  out.stamp = stamp;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (cells_[i] > 0.0f) out.data[i] = static_cast<std::int8_t>(std::lround(cells_[i] * 100.0f));
  }
  return out;
}

}  // namespace agrimap::afpcp
