// libFuzzer harness: the CDR reader and the ROS 2 message decoders. The first input byte
// picks the message type (or TFMessage), the rest is the serialized message.
#include <cstddef>
#include <cstdint>

#include "io/ros2/ros2_messages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kTypes[] = {"sensor_msgs/msg/LaserScan", "sensor_msgs/msg/PointCloud2",
                                 "nav_msgs/msg/Odometry", "sensor_msgs/msg/Imu",
                                 "sensor_msgs/msg/NavSatFix"};
  if (size < 1) return 0;
  if (data[0] % 6 == 5) {  // tf2_msgs/msg/TFMessage
    (void)agrimap::io::ros2::decode_tf(data + 1, size - 1, "fuzz");
    return 0;
  }
  agrimap::pipeline::Context ctx;
  (void)agrimap::io::ros2::decode(kTypes[data[0] % 6], data + 1, size - 1, 0, "fuzz", ctx);
  return 0;
}
