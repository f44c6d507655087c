#include "tracker.h"

#include <cmath>
#include <unordered_set>

namespace agrimap::maize {

namespace {

std::vector<Line> lines_of(const std::vector<StalkFeature>& f) {
  std::vector<Line> l;
  for (const auto& s : f) l.push_back(s.line);
  return l;
}

// A line moved by T; its point stays on it.
Line moved(const Eigen::Isometry3d& T, const Line& l) {
  return {T * l.point, T.rotation() * l.dir};
}

// Voxel-downsampled copy of `cloud` moved by T (one point per occupied voxel, the first).
std::shared_ptr<const Cloud> voxel_moved(const Cloud& cloud, const Eigen::Isometry3d& T,
                                         double voxel) {
  auto out = std::make_shared<Cloud>();
  std::unordered_set<std::uint64_t> seen;
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (const auto& p : cloud) {
    const Eigen::Vector3f q = Tf * Eigen::Vector3f(p.x, p.y, p.z);
    auto cell = [&](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel)) &
                                        0x1fffff);
    };
    const std::uint64_t key = cell(q.x()) | cell(q.y()) << 21 | cell(q.z()) << 42;
    if (!seen.insert(key).second) continue;
    out->push_back(at_position(p, q));
  }
  return out;
}

// True when `delta` turns more than `max_turn` [rad] (> 0) about z: the sweep is skewed by the
// turn and the motion prior is kept, with a warning in `r`.
bool turning(const Eigen::Isometry3d& delta, double max_turn, RegistrationResult* r) {
  if (max_turn <= 0) return false;
  const double yaw = std::abs(std::atan2(delta.linear()(1, 0), delta.linear()(0, 0)));
  if (yaw <= max_turn) return false;
  r->used_prior = true;
  r->prior_reason = PriorReason::kTurning;
  r->warnings.push_back("turning " + std::to_string(yaw * 180.0 / M_PI) +
                        " deg per sweep (over the limit): the motion prior is kept");
  return true;
}

}  // namespace

OdometryUpdate odometry_step(const OdometryState* prev, const Sweep& sweep,
                             const Eigen::Isometry3d& start, const OdometryOptions& o) {
  auto st = std::make_shared<OdometryState>(prev ? *prev : OdometryState{});
  OdometryUpdate up;
  up.tracked = sweep.features;
  std::vector<int> match(sweep.features.size(), -1);
  st->frame = prev ? prev->frame + 1 : 0;
  if (!prev) {
    st->T_world_level = start;
  } else {
    // Registered in the world frame against the recent stalks: a stalk missed in the
    // previous sweep (a ring passing between) is still matched.
    const Eigen::Isometry3d delta = sweep.odom_delta ? *sweep.odom_delta : prev->last_delta;
    const Eigen::Isometry3d prior = prev->T_world_level * delta;
    const std::vector<Line> ref = lines_of(prev->recent);
    if (turning(delta, o.registration.max_turn, &up.registration)) {
      up.registration.T_ref_cur = prior;
    } else {
      match = associate(sweep.features, prior, ref, o.association);
      up.registration = register_stalks(sweep.features, match, ref, sweep.ground_points,
                                        RefGround{prev->ground.get(), prev->T_world_level}, prior,
                                        o.registration);
    }
    if (up.registration.used_prior) match.assign(match.size(), -1);
    st->T_world_level = up.registration.T_ref_cur;
    st->last_delta = prev->T_world_level.inverse() * st->T_world_level;
  }
  // Instance ids: a matched stalk keeps its predecessor's id, an unmatched one is a new
  // candidate; a candidate matched again is promoted to a landmark.
  std::unordered_set<std::uint32_t> before;
  if (prev) {
    for (const auto& p : prev->recent) before.insert(p.plant);
  }
  for (std::size_t i = 0; i < up.tracked.size(); ++i) {
    auto& f = up.tracked[i];
    st->matchable += f.plant && before.count(f.plant);
    StalkFeature world{moved(st->T_world_level, f.line), {}, -1, f.plant};
    if (match[i] >= 0) {
      const auto k = static_cast<std::size_t>(match[i]);
      const auto& p = prev->recent[k];
      f.id = p.id;
      if (++st->seen[f.id] >= 2) ++up.promoted;
      ++st->matched;
      if (f.plant && p.plant) {
        ++st->labelled;
        st->correct += f.plant == p.plant;
      }
      world.id = f.id;
      st->recent[k] = world;
      st->last_seen[k] = st->frame;
    } else {
      f.id = st->next_id++;
      st->seen[f.id] = 0;
      world.id = f.id;
      st->recent.push_back(world);
      st->last_seen.push_back(st->frame);
    }
  }
  // Forget stalks not segmented for `window` sweeps (the map keeps them).
  std::vector<StalkFeature> keep;
  std::vector<int> keep_seen;
  std::map<int, int> seen;
  for (std::size_t k = 0; k < st->recent.size(); ++k) {
    if (st->frame - st->last_seen[k] >= std::max(1, o.window)) continue;
    keep.push_back(st->recent[k]);
    keep_seen.push_back(st->last_seen[k]);
    seen[keep.back().id] = st->seen[keep.back().id];
  }
  st->recent = std::move(keep);
  st->last_seen = std::move(keep_seen);
  st->seen = std::move(seen);
  st->ground = sweep.ground;
  ++st->sweeps;
  st->stalks += static_cast<long>(sweep.features.size());
  up.state = st;
  return up;
}

MappingUpdate mapping_step(const MapState* prev, const Sweep& sweep,
                           const Eigen::Isometry3d& T_odom_level, double stamp, const Cloud& cloud,
                           const MappingOptions& o) {
  auto st = std::make_shared<MapState>(prev ? *prev : MapState{});
  st->frame = prev ? prev->frame + 1 : 0;
  MappingUpdate up;
  up.T_world_level = st->T_world_odom * T_odom_level;
  const bool map_now = st->frame % std::max(1, o.every) == 0;
  if (map_now) {
    ++st->map_sweeps;
    std::vector<Line> near;
    std::vector<std::size_t> near_idx;
    const Eigen::Vector3d here = up.T_world_level.translation();
    for (std::size_t k = 0; k < st->landmarks.size(); ++k) {
      if ((st->landmarks[k].line.point - here).head<2>().norm() < o.map_radius) {
        near.push_back(st->landmarks[k].line);
        near_idx.push_back(k);
      }
    }
    std::vector<int> match(sweep.features.size(), -1);
    const bool turn = prev && turning(prev->T_odom_last.inverse() * T_odom_level,
                                      o.registration.max_turn, &up.registration);
    if (prev && !near.empty() && !turn) {
      match = associate(sweep.features, up.T_world_level, near, o.association);
      up.registration = register_stalks(sweep.features, match, near, sweep.ground_points,
                                        RefGround{st->key_ground.get(), st->T_world_key},
                                        up.T_world_level, o.registration);
      if (up.registration.used_prior) {
        match.assign(match.size(), -1);
      } else {
        up.T_world_level = up.registration.T_ref_cur;
        st->T_world_odom = up.T_world_level * T_odom_level.inverse();
        up.mapped = true;
      }
    }
    // Merge the sweep's stalks into the map: a matched one refines its landmark (running mean
    // of the foot point and direction), an unmatched one starts a landmark.
    for (std::size_t i = 0; i < sweep.features.size(); ++i) {
      const auto& f = sweep.features[i];
      const Line l = moved(up.T_world_level, f.line);
      double z0 = 1e9, z1 = -1e9;
      for (const auto& p : f.points) {
        const double z = (up.T_world_level * p).z();
        z0 = std::min(z0, z);
        z1 = std::max(z1, z);
      }
      if (match[i] >= 0) {
        auto& lm = st->landmarks[near_idx[static_cast<std::size_t>(match[i])]];
        const double w = 1.0 / (lm.hits + 1);
        const double t = (lm.line.point.z() - l.point.z()) / l.dir.z();
        lm.line.point = (1 - w) * lm.line.point + w * (l.point + t * l.dir);
        lm.line.dir = ((1 - w) * lm.line.dir + w * l.dir).normalized();
        lm.z_min = std::min(lm.z_min, z0);
        lm.z_max = std::max(lm.z_max, z1);
        ++lm.hits;
      } else {
        st->landmarks.push_back({l, z0, z1, 1, f.plant});
      }
    }
    st->key_ground = sweep.ground;
    st->T_world_key = up.T_world_level;
    st->chunks.push_back(voxel_moved(cloud, up.T_world_level, o.voxel));
  }
  st->poses.emplace_back(stamp, up.T_world_level);
  st->T_odom_last = T_odom_level;
  up.state = st;
  return up;
}

}  // namespace agrimap::maize
