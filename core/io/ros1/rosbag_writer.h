// Writes ROS 1 bags (format 2.0) through Debian's rosbag_storage, atomically: the bag is
// written beside the target and renamed over it, so a failed write leaves an old file intact.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/expected.h"
#include "model/laser_scan.h"
#include "model/odometry.h"
#include "model/transform_tree.h"

namespace agrimap::io {

enum class BagCompression { kNone, kBz2, kLz4 };

// The messages to write, by topic. Each message's header stamp is also its bag time.
struct Ros1BagContent {
  std::map<std::string, std::vector<LaserScan>> scans;         // sensor_msgs/LaserScan
  std::map<std::string, std::vector<PointCloudFrame>> clouds;  // sensor_msgs/PointCloud2
  std::map<std::string, std::vector<Odometry>> odometry;       // nav_msgs/Odometry
  std::vector<StampedTransform> tf;                            // /tf, one TFMessage per transform
  std::vector<StampedTransform> tf_static;  // /tf_static, one TFMessage holding all
};

// Errors name the file. Clouds are written with fields x y z intensity ring time, plus
// `label` (uint8) and `plant_id` (uint32) when the frame carries per-point ground truth; a
// label array whose size differs from the cloud's is an error.
Status write_ros1_bag(const std::string& path, const Ros1BagContent& content,
                      BagCompression compression = BagCompression::kNone);

}  // namespace agrimap::io
