#include "io/ros2/ros2_encode.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <type_traits>

#include "io/ros1/ros1_convert.h"
#include "io/ros2/ros2_messages.h"

namespace agrimap::io::ros2 {
namespace {

// Plain little-endian CDR; every value aligned to its size from the end of the header.
class CdrWriter {
 public:
  CdrWriter() : s_("\x00\x01\x00\x00", 4) {}
  template <class T>
  void put(T v) {
    static_assert(std::is_arithmetic<T>::value, "primitives only");
    align(sizeof(T));
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the targets we build for are little-endian
    s_.append(b, sizeof(T));
  }
  void put(const std::string& v) {
    put(static_cast<std::uint32_t>(v.size() + 1));  // the length counts the NUL
    s_ += v;
    s_.push_back('\0');
  }
  template <class T>
  void sequence(const std::vector<T>& v) {
    put(static_cast<std::uint32_t>(v.size()));
    if (v.empty()) return;
    align(sizeof(T));
    s_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string take() { return std::move(s_); }

 private:
  void align(std::size_t n) {
    while ((s_.size() - 4) % n) s_.push_back('\0');
  }
  std::string s_;
};

void put(CdrWriter& w, const std_msgs::Header& h) {
  w.put(static_cast<std::int32_t>(h.stamp.sec));
  w.put(static_cast<std::uint32_t>(h.stamp.nsec));
  w.put(h.frame_id);
}

void put(CdrWriter& w, const geometry_msgs::Vector3& v) {
  for (double x : {v.x, v.y, v.z}) w.put(x);
}

void put(CdrWriter& w, const geometry_msgs::Quaternion& q) {
  for (double x : {q.x, q.y, q.z, q.w}) w.put(x);
}

template <std::size_t N>
void put(CdrWriter& w, const boost::array<double, N>& a) {
  for (double x : a) w.put(x);
}

std::uint64_t nanoseconds(const ros::Time& t) {
  return static_cast<std::uint64_t>(t.sec) * 1000000000ull + t.nsec;
}

}  // namespace

EncodedMessage encode(const LaserScan& scan) {
  const sensor_msgs::LaserScan m = ros1::to_ros(scan);
  CdrWriter w;
  put(w, m.header);
  for (float f : {m.angle_min, m.angle_max, m.angle_increment, m.time_increment, m.scan_time,
                  m.range_min, m.range_max}) {
    w.put(f);
  }
  w.sequence(m.ranges);
  w.sequence(m.intensities);
  return {"sensor_msgs/msg/LaserScan", w.take(), nanoseconds(m.header.stamp)};
}

EncodedMessage encode(const PointCloudFrame& cloud) {
  const sensor_msgs::PointCloud2 m = ros1::to_ros(cloud);
  CdrWriter w;
  put(w, m.header);
  w.put(m.height);
  w.put(m.width);
  w.put(static_cast<std::uint32_t>(m.fields.size()));
  for (const auto& f : m.fields) {
    w.put(f.name);
    w.put(f.offset);
    w.put(f.datatype);
    w.put(f.count);
  }
  w.put(static_cast<std::uint8_t>(m.is_bigendian));
  w.put(m.point_step);
  w.put(m.row_step);
  w.sequence(m.data);
  w.put(static_cast<std::uint8_t>(m.is_dense));
  return {"sensor_msgs/msg/PointCloud2", w.take(), nanoseconds(m.header.stamp)};
}

EncodedMessage encode(const Odometry& odometry) {
  const nav_msgs::Odometry m = ros1::to_ros(odometry);
  CdrWriter w;
  put(w, m.header);
  w.put(m.child_frame_id);
  const auto& p = m.pose.pose.position;
  for (double x : {p.x, p.y, p.z}) w.put(x);
  put(w, m.pose.pose.orientation);
  put(w, m.pose.covariance);
  put(w, m.twist.twist.linear);
  put(w, m.twist.twist.angular);
  put(w, m.twist.covariance);
  return {"nav_msgs/msg/Odometry", w.take(), nanoseconds(m.header.stamp)};
}

EncodedMessage encode(const std::vector<StampedTransform>& transforms) {
  CdrWriter w;
  w.put(static_cast<std::uint32_t>(transforms.size()));
  std::uint64_t first = transforms.empty() ? 0 : ~std::uint64_t{0};
  for (const auto& t : transforms) {
    const geometry_msgs::TransformStamped m = ros1::to_ros(t);
    first = std::min(first, nanoseconds(m.header.stamp));
    put(w, m.header);
    w.put(m.child_frame_id);
    put(w, m.transform.translation);
    put(w, m.transform.rotation);
  }
  return {"tf2_msgs/msg/TFMessage", w.take(), first};
}

std::string ros2msg_schema(const std::string& type) {
  static const std::map<std::string, std::string> kMsg = {
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/Pose", "Point position\nQuaternion orientation\n"},
      {"geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n"},
      {"geometry_msgs/Twist", "Vector3 linear\nVector3 angular\n"},
      {"geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n"},
      {"geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n"},
      {"geometry_msgs/TransformStamped",
       "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"},
      {"sensor_msgs/PointField",
       "uint8 INT8 = 1\nuint8 UINT8 = 2\nuint8 INT16 = 3\nuint8 UINT16 = 4\nuint8 INT32 = 5\n"
       "uint8 UINT32 = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n"
       "string name\nuint32 offset\nuint8 datatype\nuint32 count\n"},
      {"sensor_msgs/LaserScan",
       "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\n"
       "float32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\n"
       "float32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n"},
      {"sensor_msgs/PointCloud2",
       "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\n"
       "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n"},
      {"nav_msgs/Odometry",
       "std_msgs/Header header\nstring child_frame_id\n"
       "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
  };
  // Each type's dependencies, in the order they are appended.
  static const std::map<std::string, std::vector<std::string>> kUses = {
      {"sensor_msgs/LaserScan", {"std_msgs/Header", "builtin_interfaces/Time"}},
      {"sensor_msgs/PointCloud2",
       {"std_msgs/Header", "builtin_interfaces/Time", "sensor_msgs/PointField"}},
      {"nav_msgs/Odometry",
       {"std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/PoseWithCovariance",
        "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
        "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist", "geometry_msgs/Vector3"}},
      {"tf2_msgs/TFMessage",
       {"geometry_msgs/TransformStamped", "std_msgs/Header", "builtin_interfaces/Time",
        "geometry_msgs/Transform", "geometry_msgs/Vector3", "geometry_msgs/Quaternion"}},
  };
  const std::string ros1 = ros1_type_name(type);
  auto uses = kUses.find(ros1);
  if (uses == kUses.end()) return {};
  std::string out = kMsg.at(ros1);
  for (const auto& dep : uses->second) {
    out += std::string(80, '=') + "\nMSG: " + dep + "\n" + kMsg.at(dep);
  }
  return out;
}

}  // namespace agrimap::io::ros2
