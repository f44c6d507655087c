// agrimap model types -> CDR-encoded ROS 2 messages and their ros2msg schema texts, for the
// MCAP writer (and tests that build rosbag2 files). The mirror of ros2_messages.cpp: the model
// types go through the ROS 1 structs of ros1_convert (as the ROS 1 bag writer does) and are
// then written as plain little-endian CDR (XCDR1, header 00 01 00 00), each primitive aligned
// to its size relative to the end of the 4-byte header. Hand-written for the reason given in
// cdr_reader.h: Debian packages no ROS 2 or CDR library. Internal to agrimap_io.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/laser_scan.h"
#include "model/odometry.h"
#include "model/transform_tree.h"

namespace agrimap::io::ros2 {

// One encoded message: its ROS 2 type, CDR bytes and header stamp [ns].
struct EncodedMessage {
  std::string type;  // e.g. "sensor_msgs/msg/LaserScan"
  std::string cdr;
  std::uint64_t stamp_ns = 0;
};

EncodedMessage encode(const LaserScan& scan);         // sensor_msgs/msg/LaserScan
EncodedMessage encode(const PointCloudFrame& cloud);  // sensor_msgs/msg/PointCloud2
EncodedMessage encode(const Odometry& odometry);      // nav_msgs/msg/Odometry
// tf2_msgs/msg/TFMessage holding `transforms`; its stamp is the earliest transform's.
EncodedMessage encode(const std::vector<StampedTransform>& transforms);

// The ros2msg schema of one of the four types above: the type's .msg text, then every type it
// uses after a line of 80 '=' and "MSG: pkg/Type", as rosbag2 writes them into MCAP files.
// Empty for other types.
std::string ros2msg_schema(const std::string& type);

}  // namespace agrimap::io::ros2
