// Stamped motion and position measurements as ROS carries them: wheel/visual odometry
// (nav_msgs/Odometry), inertial (sensor_msgs/Imu) and satellite fixes (sensor_msgs/NavSatFix).
// Units: [s], [m], [rad], [m/s], [rad/s], [m/s^2], [deg] for latitude/longitude.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/trajectory.h"

namespace agrimap {

// Pose of `child_frame_id` in `frame_id` (T_frame_child) and its twist in the child frame.
struct Odometry {
  double stamp = 0.0;                                               // [s]
  std::string frame_id = "odom";                                    // parent frame
  std::string child_frame_id = "base_link";                         // body frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // [m] in frame_id
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body in frame_id
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        // [m/s] in child frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // [rad/s] in child frame
  std::array<double, 36> pose_covariance{};                         // row-major x y z rx ry rz
  std::array<double, 36> twist_covariance{};                        // row-major
};

// Inertial measurement in the sensor frame `frame_id`.
struct Imu {
  double stamp = 0.0;                                               // [s]
  std::string frame_id;                                             // sensor frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // sensor in world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();    // [m/s^2]
  std::array<double, 9> orientation_covariance{};  // [0] == -1: no orientation estimate
  std::array<double, 9> angular_velocity_covariance{};
  std::array<double, 9> linear_acceleration_covariance{};
};

// A GNSS fix in WGS 84 (sensor_msgs/NavSatFix semantics).
struct GnssFix {
  double stamp = 0.0;                           // [s]
  std::string frame_id;                         // antenna frame
  int status = -1;                              // -1 no fix, 0 fix, 1 SBAS, 2 GBAS (RTK)
  std::uint16_t service = 0;                    // bit mask: 1 GPS, 2 GLONASS, 4 COMPASS, 8 GALILEO
  double latitude = 0.0;                        // [deg], + north
  double longitude = 0.0;                       // [deg], + east
  double altitude = 0.0;                        // [m] above the WGS 84 ellipsoid
  std::array<double, 9> position_covariance{};  // [m^2], east north up, row-major
  std::uint8_t covariance_type = 0;             // 0 unknown, 1 approximated, 2 diagonal, 3 known
};

// A planar pose with a stamp: a reference trajectory sample from a 2D laser log.
struct StampedPose2 {
  double stamp = 0.0;  // [s]
  Pose2 pose;          // [m], [rad] counter-clockwise from +x
};

// Approximate memory [bytes], used by the step cache's budget.
std::size_t product_bytes(const Odometry& odometry);
std::size_t product_bytes(const Imu& imu);
std::size_t product_bytes(const GnssFix& fix);

}  // namespace agrimap
