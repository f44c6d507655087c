// Deskew of a sweep by constant velocity. A spinning LiDAR fires over the whole sweep (0.1 s),
// so in a headland turn (9.5 deg per sweep) a stalk 5 m away smears by ~0.8 m across its
// ring's firings; each point is moved to where it would have been seen at the sweep's stamp,
// by the share time / dt of the wheel odometry's last motion (T_prev_cur over dt seconds).
// Written here: PCL has no per-point-time deskew, and the pose interpolation is a few lines.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "model/point_types.h"

namespace agrimap::maize {

// The wheel pose (level frame, T_odom_level) at a sweep's stamp, kept for the next sweep.
struct WheelAt {
  double stamp = 0.0;
  Eigen::Isometry3d T_odom_level = Eigen::Isometry3d::Identity();
};

// Moves each point of `level` (level frame at the stamp, `time` [s] after the stamp) by
// interp(delta, time / dt), delta = T_prev_cur of the level frame over the dt [s] before the
// sweep. Returns the largest point displacement [m]; nothing is moved (and nullopt returned)
// when dt <= 0 or a point's time lies outside [-dt, 2 dt] (not relative to the stamp).
std::optional<double> deskew_sweep(Cloud* level, const Eigen::Isometry3d& delta, double dt);

}  // namespace agrimap::maize
