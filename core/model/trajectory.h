// Stamped SE(3) trajectories with TUM and KITTI text I/O, plus SE(2) helpers for planar robots.
//
// Frames: every pose is T_world_body, the body frame expressed in the trajectory's `frame_id`
// (a point p_body maps to p_world = T_world_body * p_body). Units: [s], [m], [rad].
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap {

// A planar pose: position [m] and heading about +z [rad], in some named 2D frame.
struct Pose2 {
  double x = 0.0;    // [m]
  double y = 0.0;    // [m]
  double yaw = 0.0;  // [rad], counter-clockwise from +x
};

// One stamped pose of the body in the world (trajectory) frame.
struct Pose3 {
  double stamp = 0.0;                                              // [s]
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();  // [m], rotation

  // From position [m] and orientation (normalised here) of the body in the world frame.
  static Pose3 from(double stamp, const Eigen::Vector3d& position,
                    const Eigen::Quaterniond& orientation);
  Eigen::Vector3d position() const { return T_world_body.translation(); }  // [m]
  Eigen::Quaterniond orientation() const { return Eigen::Quaterniond(T_world_body.rotation()); }
};

// A sequence of stamped poses of `child_frame_id` in `frame_id`, usually sorted by stamp.
struct Trajectory {
  std::string frame_id = "map";              // world frame the poses are expressed in
  std::string child_frame_id = "base_link";  // body frame whose motion is recorded
  std::vector<Pose3> poses;

  std::size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  // Sum of straight-line distances between consecutive positions [m].
  double path_length() const;
  // True when stamps never decrease.
  bool is_sorted() const;
};

// Approximate memory of a trajectory [bytes], used by the step cache's budget.
std::size_t product_bytes(const Trajectory& trajectory);

// --- SE(2) helpers -------------------------------------------------------------------------

// Wraps an angle to (-pi, pi] [rad].
double wrap_angle(double angle);
// Signed smallest rotation taking `from` to `to`, in (-pi, pi] [rad] (179 deg vs -179 deg is
// -2 deg, not 358 deg).
double angle_difference(double to, double from);
// T_a_c = T_a_b * T_b_c of planar poses.
inline Pose2 compose(const Pose2& a_b, const Pose2& b_c) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {a_b.x + c * b_c.x - s * b_c.y, a_b.y + s * b_c.x + c * b_c.y,
          wrap_angle(a_b.yaw + b_c.yaw)};
}
// T_b_a from T_a_b.
inline Pose2 inverse(const Pose2& a_b) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {-c * a_b.x - s * a_b.y, s * a_b.x - c * a_b.y, wrap_angle(-a_b.yaw)};
}
// Projects an SE(3) pose onto the x-y plane: translation x, y and yaw about +z [rad].
Pose2 to_pose2(const Eigen::Isometry3d& T);
// Lifts a planar pose to SE(3) at height z [m] with zero roll and pitch.
Eigen::Isometry3d to_isometry(const Pose2& pose, double z = 0.0);

// --- Text formats --------------------------------------------------------------------------

// TUM RGB-D format: one pose per line, `timestamp tx ty tz qx qy qz qw` ([s], [m], unit
// quaternion of T_world_body), separated by spaces, tabs or commas; '#' starts a comment.
// Quaternions are normalised on read. Errors name the file and the 1-based line.
Expected<Trajectory> read_tum(const std::string& path);
Expected<Trajectory> parse_tum(const std::string& text, const std::string& source_name);
// Writes atomically (temporary file in the same folder, then rename), shortest round-trip
// decimal representation of every number.
Status write_tum(const Trajectory& trajectory, const std::string& path);
std::string format_tum(const Trajectory& trajectory);

// KITTI odometry format: one pose per line, the 12 numbers of the 3x4 matrix [R | t] of
// T_world_body in row-major order. The format has no stamps: pose k gets stamp k [s].
// Rotation matrices are re-orthonormalised on read.
Expected<Trajectory> read_kitti(const std::string& path);
Expected<Trajectory> parse_kitti(const std::string& text, const std::string& source_name);
Status write_kitti(const Trajectory& trajectory, const std::string& path);
std::string format_kitti(const Trajectory& trajectory);

}  // namespace agrimap
