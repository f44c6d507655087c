// CDR-encoded ROS 2 messages -> agrimap model products. The CDR is read into Debian's ROS 1
// message structs (identical fields apart from the header's `seq`, which ROS 2 dropped) and
// converted by the same ros1_convert code as the ROS 1 reader, so both give the same products.
// Internal to agrimap_io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/transform_tree.h"
#include "pipeline/context.h"
#include "pipeline/product.h"

namespace agrimap::io::ros2 {

// "sensor_msgs/msg/LaserScan" -> "sensor_msgs/LaserScan" (the ROS 1 spelling agrimap lists).
std::string ros1_type_name(const std::string& ros2_type);
// True when decode() knows the type (LaserScan, PointCloud2, Odometry, Imu, NavSatFix), or
// it is tf2_msgs/msg/TFMessage (decode_tf()).
bool can_decode(const std::string& ros2_type);
// Decodes one CDR message. `where` names the message in errors and warnings (dropped
// non-finite points go to ctx.warn; scan ranges are kept as they are, REP 117).
Expected<pipeline::Product> decode(const std::string& ros2_type, const std::uint8_t* data,
                                   std::size_t size, std::uint64_t key, const std::string& where,
                                   pipeline::Context& ctx);

// Decodes a tf2_msgs/msg/TFMessage into its transforms; errors start with `where`.
Expected<std::vector<StampedTransform>> decode_tf(const std::uint8_t* data, std::size_t size,
                                                  const std::string& where);

}  // namespace agrimap::io::ros2
