#include "local_slam.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "fast_correlative_matcher.h"
#include "free_space.h"
#include "geometry2d.h"
#include "score_field.h"

namespace agrimap::afpcp {
namespace {

constexpr std::size_t kMaxMatchPoints = 400;  // matching cost bound (Cartographer: adaptive)
constexpr double kConflictMargin = 3.0;       // [cells] a return may sit behind its wall

// Coarser voxels until at most kMaxMatchPoints remain.
std::vector<Eigen::Vector2d> match_points_of(const std::vector<Eigen::Vector2d>& returns,
                                             double resolution) {
  double size = resolution;
  std::vector<Eigen::Vector2d> out = voxel_filter(returns, size);
  while (out.size() > kMaxMatchPoints && size < 2.0) {
    size *= 1.5;
    out = voxel_filter(returns, size);
  }
  return out;
}

// What the beam-conflict check kept.
struct Checked {
  MatchResult match;
  double first_share = 0.0;  // of the first match's beams crossing walls
  bool replaced = false;     // another pose won
};

// `first` (the refined branch-and-bound match), or when it sends more than conflict_share of
// the scan's beams through the submap's walls, the best by score * (1 - share) of it and up
// to conflict_alternatives poses searched outside the neighbourhoods of those before.
template <typename Refine>
Checked free_space_consistent(const MatchResult& first, const Pose2& first_search,
                              const PrecomputedGrids& grids, const RangeData& rd,
                              const std::vector<Eigen::Vector2d>& pts, const ProbabilityGrid& grid,
                              const Pose2& predicted, const BranchAndBoundOptions& window,
                              const LocalSlamOptions& o, const Refine& refine) {
  if (o.conflict_share >= 1.0) return {first, 0.0, false};  // off: no ray walk per scan
  const double margin = kConflictMargin * grid.resolution();
  const double share = beam_conflict_share(grid, rd.returns, first.pose, margin);
  Checked out{first, share, false};
  if (share <= o.conflict_share) return out;
  double best_value = first.score * (1.0 - share);
  Exclusion excluded{{first_search, first.pose}};
  for (int i = 0; i < o.conflict_alternatives; ++i) {
    const MatchResult other = match_branch_and_bound(grids, pts, predicted, window, &excluded);
    if (!other.converged) break;
    const MatchResult refined = refine(other.pose);
    const double value =
        refined.score * (1.0 - beam_conflict_share(grid, rd.returns, refined.pose, margin));
    if (value > best_value) out.match = refined, out.replaced = true, best_value = value;
    excluded.poses.push_back(other.pose);
    excluded.poses.push_back(refined.pose);
  }
  return out;
}

// Applies the planted failure when this is its frame.
bool plant(MatchResult& match, std::size_t frame, const PlantedFailure& p) {
  if (p.scan < 0 || frame != static_cast<std::size_t>(p.scan)) return false;
  match.pose = compose(match.pose, Pose2{p.distance, 0.0, p.angle});
  return true;
}

// The beam-conflict share at the pose kept: the first match's when it is that pose, else
// measured again (0 when the check is off).
double conflict_share_at(const ProbabilityGrid& grid, const RangeData& rd, const Pose2& pose,
                         const LocalSlamOptions& o, bool moved, double first_share) {
  if (o.conflict_share >= 1.0) return 0.0;
  if (!moved) return first_share;
  return beam_conflict_share(grid, rd.returns, pose, kConflictMargin * grid.resolution());
}

// keep_out_score: a doubtful match scoring under that share of the median of the last 20
// nodes' scores (at least 5 measured), unless the last node was kept out already.
bool keep_out(const LocalSlamState& s, const LocalSlamUpdate& up, const LocalSlamOptions& o,
              double* median) {
  if (!(o.keep_out_score > 0) || !up.matched || !up.quality.measured || s.nodes.empty() ||
      s.nodes.back().kept_out || !is_doubtful(up.quality, o.doubt)) {
    return false;
  }
  std::vector<double> recent;
  for (std::size_t k = s.nodes.size() > 20 ? s.nodes.size() - 20 : 0; k < s.nodes.size(); ++k) {
    if (s.nodes[k].quality.measured) recent.push_back(s.nodes[k].quality.score);
  }
  if (recent.size() < 5) return false;
  std::nth_element(recent.begin(), recent.begin() + recent.size() / 2, recent.end());
  *median = recent[recent.size() / 2];
  return up.quality.score < o.keep_out_score * *median;
}

// The motion filter and the insertion of the scan into the active submaps at up.pose.
LocalSlamUpdate insert_scan(const std::shared_ptr<LocalSlamState>& next, LocalSlamUpdate up,
                            const std::shared_ptr<const RangeData>& rd,
                            const std::shared_ptr<const std::vector<Eigen::Vector2d>>& pts,
                            const LaserScan& scan, const LocalSlamOptions& o) {
  // Motion filter.
  const double dt = scan.stamp - next->last_insert_stamp;
  const double dyaw = std::abs(angle_difference(up.pose.yaw, next->last_insert_pose.yaw));
  up.inserted = next->nodes.empty() || dt >= o.motion_filter_time ||
                distance(up.pose, next->last_insert_pose) >= o.motion_filter_distance ||
                dyaw >= o.motion_filter_angle;
  if (up.inserted && !rd->returns.empty()) {
    if (next->active.empty() ||
        next->submaps[static_cast<std::size_t>(next->active.back())]->insertions >=
            o.scans_per_submap) {
      auto fresh = std::make_shared<Submap>();
      fresh->local_pose = up.pose;
      fresh->grid = ProbabilityGrid(o.resolution);
      next->submaps.push_back(fresh);
      next->active.push_back(static_cast<int>(next->submaps.size()) - 1);
    }
    up.kept_out = keep_out(*next, up, o, &up.recent_median);
    Node node{scan.stamp, up.pose, rd, pts, {}, up.quality, up.kept_out};
    std::vector<int> still_active;
    for (int i : next->active) {
      auto copy = std::make_shared<Submap>(*next->submaps[static_cast<std::size_t>(i)]);
      if (!up.kept_out) copy->grid.insert(*rd, up.pose, o.hit_probability, o.miss_probability);
      ++copy->insertions;
      copy->finished = copy->insertions >= 2 * o.scans_per_submap;
      if (!copy->finished) still_active.push_back(i);
      next->submaps[static_cast<std::size_t>(i)] = copy;
      node.submaps.push_back(i);
    }
    next->active = still_active;
    next->nodes.push_back(std::move(node));
    next->last_insert_stamp = scan.stamp;
    next->last_insert_pose = up.pose;
  } else {
    up.inserted = false;
  }
  next->frames.push_back({scan.stamp, up.pose, static_cast<int>(next->nodes.size()) - 1});
  up.returns_local.reserve(rd->returns.size());
  for (const auto& p : rd->returns) up.returns_local.push_back(transform(up.pose, p));
  up.state = next;
  return up;
}

}  // namespace

std::size_t product_bytes(const std::shared_ptr<const LocalSlamState>& state) {
  if (!state) return 0;
  std::size_t b = sizeof(LocalSlamState) + state->frames.size() * sizeof(FramePose) +
                  state->nodes.size() * sizeof(Node);
  for (int i : state->active) b += state->submaps[static_cast<std::size_t>(i)]->grid.bytes();
  if (state->branch) b += product_bytes(state->branch->state);
  return b;
}

std::vector<Eigen::Vector2d> voxel_filter(const std::vector<Eigen::Vector2d>& points, double size) {
  if (size <= 0.0) return points;
  std::unordered_set<std::uint64_t> seen;
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : points) {
    const auto cx = static_cast<std::int64_t>(std::floor(p.x() / size));
    const auto cy = static_cast<std::int64_t>(std::floor(p.y() / size));
    const std::uint64_t key =
        (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

RangeData range_data_from_scan(const LaserScan& scan, const LocalSlamOptions& o) {
  RangeData rd;
  const double lo = std::max(o.range_min, scan.range_min);
  const double hi = scan.range_max > 0 ? std::min(o.range_max, scan.range_max) : o.range_max;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = scan.angle(i);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const double r = scan.ranges[i];
    if (std::isfinite(r) && r >= lo && r <= hi) {
      rd.returns.push_back(r * dir);
    } else if (!std::isnan(r) && !(r < lo) && o.missing_data_ray_length > 0.0) {
      rd.misses.push_back(o.missing_data_ray_length * dir);  // +inf or beyond range_max
    }
  }
  rd.returns = voxel_filter(rd.returns, o.voxel_size);
  return rd;
}

LocalSlamUpdate add_single_scan(const std::shared_ptr<const LocalSlamState>& previous,
                                const LaserScan& scan, const OdometryTrack& odometry,
                                const LocalSlamOptions& o,
                                std::optional<LocalSlamUpdate>* runner_up) {
  auto next =
      previous ? std::make_shared<LocalSlamState>(*previous) : std::make_shared<LocalSlamState>();
  LocalSlamUpdate up;
  auto rd = std::make_shared<const RangeData>(range_data_from_scan(scan, o));
  auto pts = std::make_shared<const std::vector<Eigen::Vector2d>>(
      match_points_of(rd->returns, o.resolution));

  // Prediction: the previous pose moved by the odometry motion since the previous frame.
  const Pose2 last = next->frames.empty() ? Pose2{} : next->frames.back().local_pose;
  std::optional<Pose2> odom_now;
  if (o.use_odometry && !odometry.empty()) odom_now = odometry.at(scan.stamp);
  Pose2 predicted = last;
  if (odom_now && next->last_odometry) {
    predicted = compose(last, compose(inverse(*next->last_odometry), *odom_now));
    up.odometry_used = true;
  } else if (!odom_now && next->frames.size() >= 2 && !(o.doubtful_hold && next->last_doubtful)) {
    // No odometry: constant velocity, the last frame-to-frame motion once more (what
    // Cartographer's pose extrapolator does without odometry or IMU).
    const Pose2& before = next->frames[next->frames.size() - 2].local_pose;
    predicted = compose(last, compose(inverse(before), last));
  }
  if (odom_now) next->last_odometry = odom_now;

  up.pose = predicted;
  if (!next->active.empty() && !pts->empty()) {
    const Submap& target = *next->submaps[static_cast<std::size_t>(next->active.front())];
    // Wide windows (scan-only logs with keyframes ~1 m apart): the exact branch-and-bound
    // search of the loop closer instead of the exhaustive one, and its result, not the poor
    // prediction, is what the Ceres translation term holds on to.
    const bool wide = o.online_correlative && o.correlative_branch_and_bound;
    const int cells = static_cast<int>(std::ceil(o.correlative.linear_window / o.resolution));
    const int depth =
        std::clamp(1 + static_cast<int>(std::ceil(std::log2(std::max(1, cells)))), 1, 8);
    const BranchAndBoundOptions window{o.correlative.linear_window, o.correlative.angular_window,
                                       0.0, o.correlative.translation_cost,
                                       o.correlative.rotation_cost};
    // The cells that search can read; the likelihood field is built over them plus room for
    // the Ceres refinement that follows (it starts at the search's result).
    const CellBox region =
        wide ? search_region(target.grid, *pts, predicted, window, depth) : CellBox{};
    constexpr int kCeresRoom = 10;  // [cells]
    const CellBox reach{region.x0 - kCeresRoom, region.y0 - kCeresRoom, region.x1 + kCeresRoom,
                        region.y1 + kCeresRoom};
    std::optional<ScoreField> field;
    if (o.match_score == MatchScore::kLikelihood) {
      field = ScoreField::likelihood(target.grid, o.likelihood_sigma, o.likelihood_unknown,
                                     wide ? &reach : nullptr);
    }
    auto refine = [&](const Pose2& ceres_target, const Pose2& initial) {
      return field ? match_ceres(*field, *pts, ceres_target, initial, o.ceres)
                   : match_ceres(target.grid, *pts, ceres_target, initial, o.ceres);
    };
    if (wide) {
      std::optional<ScoreField> probabilities;
      const ScoreField& scores =
          field ? *field : probabilities.emplace(ScoreField::probability(target.grid));
      // Levels only where this search can look, not over the whole submap, in storage kept
      // from the previous scan of this thread (one search region's worth, until it ends).
      thread_local PrecomputedGrids grids;
      grids.assign(scores, depth, region);
      const MatchResult r = match_branch_and_bound(grids, *pts, predicted, window);
      if (r.converged) {
        const Checked c = free_space_consistent(refine(r.pose, r.pose), r.pose, grids, *rd, *pts,
                                                target.grid, predicted, window, o,
                                                [&](const Pose2& p) { return refine(p, p); });
        up.match = c.match;
        up.conflict_share = c.first_share;
        up.conflict_replaced = c.replaced;
      } else {
        up.match = refine(predicted, predicted);
      }
      up.planted = plant(up.match, next->frames.size(), o.plant);
      const double share = conflict_share_at(target.grid, *rd, up.match.pose, o,
                                             up.conflict_replaced || up.planted, up.conflict_share);
      up.quality =
          measure_match_quality(grids, scores, *pts, up.match.pose, predicted, window, share);
    } else {
      const Pose2 initial =
          !o.online_correlative
              ? predicted
              : (field ? match_correlative(*field, *pts, predicted, o.correlative)
                       : match_correlative(target.grid, *pts, predicted, o.correlative))
                    .pose;
      up.match = refine(predicted, initial);
      up.planted = plant(up.match, next->frames.size(), o.plant);
    }
    up.pose = up.match.pose;
    up.matched = true;
    next->last_score = up.match.score;
    next->last_doubtful = is_doubtful(up.quality, o.doubt);
  }

  if (runner_up && up.matched && next->last_doubtful && up.quality.has_runner_up) {
    LocalSlamUpdate other = up;
    other.pose = other.match.pose = up.quality.runner_up_pose;
    other.match.score = up.quality.runner_up;
    other.quality.score = up.quality.runner_up;
    other.quality.runner_up = up.quality.score;
    other.quality.margin = -up.quality.margin;
    other.quality.runner_up_pose = up.pose;
    other.planted = false;
    *runner_up =
        insert_scan(std::make_shared<LocalSlamState>(*next), std::move(other), rd, pts, scan, o);
  }
  return insert_scan(next, std::move(up), rd, pts, scan, o);
}

}  // namespace agrimap::afpcp
