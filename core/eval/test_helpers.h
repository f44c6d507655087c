// Shared builders for the metric tests (test-only header, not installed).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "model/trajectory.h"

namespace agrimap::eval::testing {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double d) { return d * kPi / 180.0; }

// Pose from stamp [s], position [m] and roll/pitch/yaw [rad] (R = Rz Ry Rx).
inline Pose3 make_pose(double stamp, double x, double y, double z = 0.0, double yaw = 0.0,
                       double pitch = 0.0, double roll = 0.0) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return Pose3::from(stamp, Eigen::Vector3d(x, y, z), q);
}

// Straight line along +x: pose k at stamp k * dt [s] and x = k * step [m].
inline Trajectory line(int count, double step = 1.0, double dt = 1.0) {
  Trajectory t;
  for (int k = 0; k < count; ++k) t.poses.push_back(make_pose(k * dt, k * step, 0.0));
  return t;
}

// A non-planar 3D curve with changing attitude, so every alignment is fully determined.
inline Trajectory wiggly(int count) {
  Trajectory t;
  for (int k = 0; k < count; ++k) {
    const double s = 0.3 * k;
    t.poses.push_back(make_pose(0.1 * k, 2.0 * std::cos(s), 3.0 * std::sin(s),
                                0.5 * s + 0.2 * std::sin(2 * s), s, 0.1 * std::sin(s),
                                0.05 * std::cos(s)));
  }
  return t;
}

// Every pose of `t` moved by `T` (T * T_world_body).
inline Trajectory transformed(const Trajectory& t, const Eigen::Isometry3d& T) {
  Trajectory out = t;
  for (Pose3& p : out.poses) p.T_world_body = T * p.T_world_body;
  return out;
}

}  // namespace agrimap::eval::testing
