// A greenhouse run: the robot drives every aisle at constant speed with the LiDAR spinning,
// giving the PointCloud2 sweeps, wheel odometry, TF and the true trajectory that the afpcp
// paper's experiments record (Sec. 2.3).
#pragma once

#include "greenhouse.h"
#include "lidar.h"
#include "model/trajectory.h"
#include "motion.h"
#include "pipeline/context.h"
#include "recording.h"

namespace agrimap::agrisim {

struct GreenhouseRunConfig {
  GreenhouseConfig scene;
  LidarConfig lidar;
  OdometryModel odometry;
  double speed = 0.2;           // [m/s]
  double sensor_height = 0.75;  // [m] LiDAR origin above the floor
  double duration = 0.0;        // [s] of driving to simulate; 0: the whole path
  double time_offset = 1000.0;  // [s] stamp of the start (ROS time must be positive)
  std::uint64_t seed = 1;
  Compression compression = Compression::kLz4;  // of the bag's chunks
};

struct GreenhouseRun {
  SimRecording recording;  // greenhouse.bag: /rslidar_points, /odom, /tf, /tf_static
  SweepStats stats;
};

// Progress and cancel through `ctx`; an error when cancelled.
agrimap::Expected<GreenhouseRun> simulate_greenhouse(const GreenhouseRunConfig& config,
                                                     agrimap::pipeline::Context& ctx);

// The aisles the robot drives: outside the outer rows and between all rows [m].
std::vector<double> aisles_of(const Greenhouse& g, double row_spacing);

}  // namespace agrimap::agrisim
