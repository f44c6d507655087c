// A maize-field run as the semantic-LOAM paper records it (Sec. 2.1, 3.1): a 32-ring LiDAR
// like the RS-LiDAR-32 (40 deg vertical field, 0.4-200 m) at 1.2 m, tilted 0 to -15 deg, on a
// robot that drives the lanes at 0.5 m/s over uneven ground, pitching and rolling with it.
// Leaves sway from sweep to sweep; every point carries its true class and plant id (fields
// `label` and `plant_id`). Ground truth is the base pose at a GNSS-like rate.
#pragma once

#include <memory>

#include "lidar.h"
#include "maize.h"
#include "motion.h"
#include "pipeline/context.h"
#include "recording.h"

namespace agrimap::agrisim {

// 32 rings evenly over -25..+15 deg, 1800 firings per turn at 10 Hz, 0.4-200 m, 2 cm noise,
// mounted with a pitch of `tilt` [deg] (down < 0).
LidarConfig rs_lidar_32(double tilt = 0.0);

struct MaizeRunConfig {
  MaizeConfig field;
  LidarConfig lidar = rs_lidar_32(-10.0);  // lidar.tilt: the mounting pitch, 0 to -15 deg
  OdometryModel odometry;
  double sensor_height = 1.2;   // [m] LiDAR above the ground under the robot
  double speed = 0.5;           // [m/s]
  int passes = 2;               // lanes driven, the middle ones, joined by headland turns
  double duration = 0.0;        // [s] of driving; 0: all passes
  double gnss_rate = 10.0;      // [Hz] ground-truth poses
  double gnss_noise = 0.0;      // [m] std of the ground-truth position error; 0: exact
  double time_offset = 1000.0;  // [s] stamp of the start
  std::uint64_t seed = 1;
  Compression compression = Compression::kLz4;  // of the bag's chunks
};

struct MaizeRun {
  SimRecording recording;  // maize.bag: /rslidar_points (labelled), /odom, /tf, /tf_static
  SweepStats stats;
  std::shared_ptr<const MaizeField> field;
  std::function<Eigen::Isometry3d(double t)> base;  // map <- base_link at run time t [s]
  Eigen::Isometry3d base_to_sensor;                 // base_link <- rslidar (height, tilt)
  std::size_t leaf_discs = 0;                       // per sweep
};

agrimap::Expected<MaizeRun> simulate_maize(const MaizeRunConfig& config,
                                           agrimap::pipeline::Context& ctx);

// Pose of a robot standing on the terrain at a planar pose: on the ground, pitched and
// rolled by the ground's slope over its footprint.
Eigen::Isometry3d pose_on_terrain(const MaizeField& field, const Pose2& p);

}  // namespace agrimap::agrisim
