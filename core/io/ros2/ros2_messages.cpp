#include "io/ros2/ros2_messages.h"

#include "io/ros1/ros1_convert.h"
#include "io/ros2/cdr_reader.h"

namespace agrimap::io::ros2 {
namespace {

bool read_header(CdrReader& r, std_msgs::Header* h) {
  std::int32_t sec = 0;
  std::uint32_t nsec = 0;
  r.read(&sec);
  r.read(&nsec);
  r.read(&h->frame_id);
  h->stamp.sec = static_cast<std::uint32_t>(sec);
  h->stamp.nsec = nsec;
  return r.ok();
}

void read_vector3(CdrReader& r, geometry_msgs::Vector3* v) {
  r.read(&v->x);
  r.read(&v->y);
  r.read(&v->z);
}

void read_quaternion(CdrReader& r, geometry_msgs::Quaternion* q) {
  r.read(&q->x);
  r.read(&q->y);
  r.read(&q->z);
  r.read(&q->w);
}

template <std::size_t N>
void read_array(CdrReader& r, boost::array<double, N>* a) {
  r.read_doubles(a->data(), N);
}

void read(CdrReader& r, sensor_msgs::LaserScan* m) {
  read_header(r, &m->header);
  for (float* f : {&m->angle_min, &m->angle_max, &m->angle_increment, &m->time_increment,
                   &m->scan_time, &m->range_min, &m->range_max}) {
    r.read(f);
  }
  r.read(&m->ranges);
  r.read(&m->intensities);
}

void read(CdrReader& r, sensor_msgs::PointCloud2* m) {
  read_header(r, &m->header);
  r.read(&m->height);
  r.read(&m->width);
  std::uint32_t n = 0;
  if (r.read_length(&n, 9)) {  // a field is at least a length, an offset and a type
    m->fields.resize(n);
    for (auto& f : m->fields) {
      r.read(&f.name);
      r.read(&f.offset);
      r.read(&f.datatype);
      r.read(&f.count);
    }
  }
  bool big = false;
  r.read(&big);
  m->is_bigendian = big;
  r.read(&m->point_step);
  r.read(&m->row_step);
  r.read(&m->data);
  bool dense = false;
  r.read(&dense);
  m->is_dense = dense;
}

void read(CdrReader& r, nav_msgs::Odometry* m) {
  read_header(r, &m->header);
  r.read(&m->child_frame_id);
  r.read(&m->pose.pose.position.x);
  r.read(&m->pose.pose.position.y);
  r.read(&m->pose.pose.position.z);
  read_quaternion(r, &m->pose.pose.orientation);
  read_array(r, &m->pose.covariance);
  read_vector3(r, &m->twist.twist.linear);
  read_vector3(r, &m->twist.twist.angular);
  read_array(r, &m->twist.covariance);
}

void read(CdrReader& r, sensor_msgs::Imu* m) {
  read_header(r, &m->header);
  read_quaternion(r, &m->orientation);
  read_array(r, &m->orientation_covariance);
  read_vector3(r, &m->angular_velocity);
  read_array(r, &m->angular_velocity_covariance);
  read_vector3(r, &m->linear_acceleration);
  read_array(r, &m->linear_acceleration_covariance);
}

void read(CdrReader& r, sensor_msgs::NavSatFix* m) {
  read_header(r, &m->header);
  r.read(&m->status.status);
  r.read(&m->status.service);
  r.read(&m->latitude);
  r.read(&m->longitude);
  r.read(&m->altitude);
  read_array(r, &m->position_covariance);
  r.read(&m->position_covariance_type);
}

void read(CdrReader& r, geometry_msgs::TransformStamped* m) {
  read_header(r, &m->header);
  r.read(&m->child_frame_id);
  read_vector3(r, &m->transform.translation);
  read_quaternion(r, &m->transform.rotation);
}

}  // namespace

std::string ros1_type_name(const std::string& ros2_type) {
  const auto p = ros2_type.find("/msg/");
  return p == std::string::npos ? ros2_type : ros2_type.substr(0, p) + ros2_type.substr(p + 4);
}

bool can_decode(const std::string& t) {
  return t == "sensor_msgs/msg/LaserScan" || t == "sensor_msgs/msg/PointCloud2" ||
         t == "nav_msgs/msg/Odometry" || t == "sensor_msgs/msg/Imu" ||
         t == "sensor_msgs/msg/NavSatFix" || t == "tf2_msgs/msg/TFMessage";
}

Expected<std::vector<StampedTransform>> decode_tf(const std::uint8_t* data, std::size_t size,
                                                  const std::string& where) {
  CdrReader r(data, size);
  std::uint32_t n = 0;
  // A TransformStamped is at least 8 (stamp) + 4 + 4 (two strings) + 56 (7 doubles) bytes.
  r.read_length(&n, 72);
  std::vector<StampedTransform> out;
  for (std::uint32_t i = 0; i < n && r.ok(); ++i) {
    geometry_msgs::TransformStamped m;
    read(r, &m);
    if (r.ok()) out.push_back(ros1::from_ros(m));
  }
  if (!r.ok()) return Error{where + ": corrupt tf2_msgs/msg/TFMessage (" + r.error() + ")"};
  return out;
}

Expected<pipeline::Product> decode(const std::string& type, const std::uint8_t* data,
                                   std::size_t size, std::uint64_t key, const std::string& where,
                                   pipeline::Context& ctx) {
  CdrReader r(data, size);
  auto bad = [&]() { return Error{where + ": corrupt " + type + " (" + r.error() + ")"}; };
  if (type == "sensor_msgs/msg/LaserScan") {
    sensor_msgs::LaserScan m;
    read(r, &m);
    if (!r.ok()) return bad();
    return pipeline::Product::make(ros1::from_ros(m), key);
  }
  if (type == "sensor_msgs/msg/PointCloud2") {
    sensor_msgs::PointCloud2 m;
    read(r, &m);
    if (!r.ok()) return bad();
    std::size_t dropped = 0;
    auto frame = ros1::from_ros(m, &dropped);
    if (!frame.ok()) return Error{where + ": " + frame.error()};
    if (dropped) ctx.warn(where + ": dropped " + std::to_string(dropped) + " non-finite points");
    return pipeline::Product::make(std::move(*frame), key);
  }
  if (type == "nav_msgs/msg/Odometry") {
    nav_msgs::Odometry m;
    read(r, &m);
    if (!r.ok()) return bad();
    return pipeline::Product::make(ros1::from_ros(m), key);
  }
  if (type == "sensor_msgs/msg/Imu") {
    sensor_msgs::Imu m;
    read(r, &m);
    if (!r.ok()) return bad();
    return pipeline::Product::make(ros1::from_ros(m), key);
  }
  if (type == "sensor_msgs/msg/NavSatFix") {
    sensor_msgs::NavSatFix m;
    read(r, &m);
    if (!r.ok()) return bad();
    return pipeline::Product::make(ros1::from_ros(m), key);
  }
  return Error{where + ": no decoder for " + type};
}

}  // namespace agrimap::io::ros2
