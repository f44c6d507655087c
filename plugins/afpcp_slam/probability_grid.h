// Cartographer-style probability grid: per-cell occupancy probability updated by hit/miss odds,
// growing to hold what is inserted. Cells are in a named 2D frame (the local SLAM frame for
// submaps, the map frame for the final map); cell (cx, cy) covers
// [origin + c * resolution, origin + (c + 1) * resolution).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "model/occupancy_grid.h"
#include "model/trajectory.h"

namespace agrimap::afpcp {

// Probability bounds of known cells; unknown cells count as kMinProbability when matching.
inline constexpr float kMinProbability = 0.1f;
inline constexpr float kMaxProbability = 0.9f;

// One scan ready for insertion and matching, in the base frame at the scan time [m].
struct RangeData {
  std::vector<Eigen::Vector2d> returns;  // endpoints with a return
  std::vector<Eigen::Vector2d> misses;   // ends of free rays for beams without a return
};

class ProbabilityGrid {
 public:
  explicit ProbabilityGrid(double resolution = 0.05) : resolution_(resolution) {}

  double resolution() const { return resolution_; }  // [m/cell]
  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector2d& origin() const { return origin_; }  // [m] corner of cell (0, 0)
  bool empty() const { return width_ == 0; }

  // Cell containing `p` [m] (may be outside: check contains()).
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const;
  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  // Probability in [0.1, 0.9], or 0 for an unknown or outside cell.
  float raw(int cx, int cy) const { return contains(cx, cy) ? cells_[index(cx, cy)] : 0.0f; }
  // Probability for matching: unknown and outside cells are kMinProbability.
  float probability(int cx, int cy) const {
    const float p = raw(cx, cy);
    return p > 0.0f ? p : kMinProbability;
  }

  // Inserts one scan taken at `pose` (T_frame_base): every cell holding a return gets a hit,
  // every other cell crossed by a beam a miss, at most one update per cell and scan (a hit
  // wins). Unknown cells take the update probability; known ones multiply their odds by it.
  void insert(const RangeData& scan_base, const Pose2& pose, double hit_probability,
              double miss_probability);

  // The grid as nav_msgs-style occupancy [%], -1 unknown, in frame `frame_id`.
  OccupancyGrid to_occupancy_grid(const std::string& frame_id, double stamp) const;
  std::size_t bytes() const { return cells_.size() * sizeof(float) + sizeof(*this); }

 private:
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(cx);
  }
  void grow_to(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  void update(int cx, int cy, float p_update, std::uint32_t token);

  double resolution_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0, height_ = 0;
  std::vector<float> cells_;
  std::vector<std::uint32_t> touched_;  // insertion token of each cell's last update
  std::uint32_t token_ = 0;
};

}  // namespace agrimap::afpcp
