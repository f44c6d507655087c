// Writes MCAP files (https://mcap.dev/spec) with the ROS 2 profile: CDR messages, ros2msg
// schemas, one channel per topic, chunks (zstd, lz4 or none) each followed by its message
// index records, and a summary section (schemas, channels, statistics, chunk indexes, summary
// offsets) with a footer, so indexed readers list the file without reading message data.
// The file is written beside the target and renamed over it (write_atomically).
//
// Hand-written: Debian 12 packages no MCAP library (see ros2_dataset.h); the record layout is
// small and shared with our reader (mcap_records.h).
#pragma once

#include <cstddef>
#include <string>

#include "io/ros1/rosbag_writer.h"  // Ros1BagContent: the same messages, whatever the container
#include "model/expected.h"

namespace agrimap::io {

struct McapWriteOptions {
  std::string compression = "zstd";   // "zstd", "lz4" or "" (uncompressed chunks)
  std::size_t chunk_size = 1u << 20;  // [bytes] of uncompressed records per chunk
};

// Topics and types as the ROS 1 writer: scans sensor_msgs/msg/LaserScan, clouds
// sensor_msgs/msg/PointCloud2 (x y z intensity ring time), odometry nav_msgs/msg/Odometry,
// `tf` on /tf (one TFMessage per transform) and `tf_static` on /tf_static (one TFMessage
// holding all). Log and publish times are the header stamps. Errors name the file.
Status write_mcap(const std::string& path, const Ros1BagContent& content,
                  const McapWriteOptions& options = {});

}  // namespace agrimap::io
