// Synthetic planar scenes for the SLAM tests: a room with pillars, seen as exact returns.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry2d.h"
#include "local_slam.h"
#include "model/laser_scan.h"

namespace agrimap::afpcp::testing {

// Segments of a 10 m x 7 m room with three pillars (map frame) [m].
inline std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> room() {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> s = {
      {{-4, -3}, {6, -3}}, {{6, -3}, {6, 4}}, {{6, 4}, {-4, 4}}, {{-4, 4}, {-4, -3}}};
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(3, -1.2), Eigen::Vector2d(-2, 2.2)}) {
    const double h = 0.25;
    s.push_back({c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h)});
    s.push_back({c + Eigen::Vector2d(h, -h), c + Eigen::Vector2d(h, h)});
    s.push_back({c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h)});
    s.push_back({c + Eigen::Vector2d(-h, h), c + Eigen::Vector2d(-h, -h)});
  }
  // A diagonal wall piece, so no direction is degenerate.
  s.push_back({{-3.5, -1.0}, {-1.5, -2.5}});
  return s;
}

using Segments = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;

// A 360-degree scan of `segments` from `pose` (T_map_base), ranges by ray casting.
inline LaserScan scan_of(const Segments& segments, const Pose2& pose, double stamp, int beams) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.frame_id = "base_link";
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / beams;
  scan.range_min = 0.1;
  scan.range_max = 30.0;
  const Eigen::Vector2d o(pose.x, pose.y);
  for (int i = 0; i < beams; ++i) {
    const double a = pose.yaw + scan.angle(static_cast<std::size_t>(i));
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [p, q] : segments) {
      const Eigen::Vector2d e = q - p;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = p - o;
      const double t = (w.x() * (-e.y()) - w.y() * (-e.x())) / den;
      const double u = (d.x() * w.y() - d.y() * w.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.ranges.push_back(static_cast<float>(best));
  }
  return scan;
}

// A scan of room() from `pose`.
inline LaserScan scan_of_room(const Pose2& pose, double stamp, int beams = 720) {
  return scan_of(room(), pose, stamp, beams);
}

// Scan-only local SLAM as the CARMEN presets run it (branch and bound on the likelihood field).
inline LocalSlamOptions scan_only_options() {
  LocalSlamOptions o;
  o.use_odometry = false;
  o.correlative_branch_and_bound = true;
  o.match_score = MatchScore::kLikelihood;
  o.likelihood_sigma = 0.15;
  o.correlative.linear_window = 1.5;
  o.correlative.angular_window = 45.0 * M_PI / 180.0;
  o.range_max = 30.0;
  return o;
}

// Scan-only local SLAM on two keyframes of the room, at the identity and at `second`: the pose
// local SLAM gives the second one.
inline Pose2 second_keyframe(const Pose2& second, LocalSlamOptions o) {
  o.use_odometry = false;
  const OdometryTrack none;
  auto a = add_scan(nullptr, scan_of_room({}, 0.0), none, o);
  return add_scan(a.state, scan_of_room(second, 1.0), none, o).pose;
}

}  // namespace agrimap::afpcp::testing
