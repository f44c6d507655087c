// What a simulated robot run produces, and how it is written: a ROS 1 bag, the true
// trajectory as TUM and the scene description as JSON, all written atomically.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "io/ros1/rosbag_writer.h"
#include "lidar.h"
#include "model/trajectory.h"
#include "motion.h"
#include "pipeline/exportable.h"

namespace agrimap::agrisim {

struct SimRecording {
  std::string bag_name;  // e.g. "greenhouse.bag"
  agrimap::io::Ros1BagContent bag;
  agrimap::Trajectory truth;   // base_link in map
  nlohmann::json description;  // scene, sensor, geometry used by the evaluations
};

// Chunk compression of a recorded bag, in the order of the `compression` parameter's choices
// ("none", "lz4", "bz2"), which is not io::BagCompression's.
enum class Compression { kNone, kLz4, kBz2 };
agrimap::io::BagCompression bag_compression(Compression compression);

// Adds the true trajectory (map -> base_link), the wheel odometry on /odom and its TF
// (odom -> base_link) for samples up to `duration` [s], stamped t0 + sample time.
void add_motion(const std::vector<TruthSample>& truth, const std::vector<OdomSample>& odom,
                double t0, double duration, SimRecording* recording);

// T of a planar pose at height z [m].
Eigen::Isometry3d planar(double x, double y, double yaw, double z = 0.0);

// Pose of a level sensor `height` [m] above a robot that drives `path` at `speed` [m/s]:
// map <- sensor at time t [s], held at the pose of time `end` [s] after it.
SensorPoseFn sensor_on_path(const Path& path, double speed, double end, double height);

// Wraps a recording as an exportable product.
agrimap::pipeline::ExportablePtr make_exportable(SimRecording recording,
                                                 agrimap::io::BagCompression compression);

}  // namespace agrimap::agrisim
