#include "io/ros1/ros1_convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "io/cloud/packed_colour.h"

namespace agrimap::io::ros1 {
namespace {

Eigen::Quaterniond quat(const geometry_msgs::Quaternion& q) {
  Eigen::Quaterniond out(q.w, q.x, q.y, q.z);
  return out.squaredNorm() > 0.0 ? out.normalized() : Eigen::Quaterniond::Identity();
}
geometry_msgs::Quaternion quat(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion out;
  out.w = q.w();
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  return out;
}
Eigen::Vector3d vec(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }
geometry_msgs::Vector3 vec(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 out;
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
  return out;
}

// One field of a PointCloud2 point, read as double whatever its stored type.
struct FieldReader {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  static std::size_t size_of(std::uint8_t t) {
    static const std::size_t sizes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
    return t < 9 ? sizes[t] : 0;
  }
  double read(const std::uint8_t* p) const {
    p += offset;
    switch (datatype) {
      case sensor_msgs::PointField::INT8:
        return static_cast<double>(*reinterpret_cast<const std::int8_t*>(p));
      case sensor_msgs::PointField::UINT8:
        return static_cast<double>(*p);
      default:
        break;
    }
    auto load = [p](auto v) {
      std::memcpy(&v, p, sizeof(v));
      return static_cast<double>(v);
    };
    switch (datatype) {
      case sensor_msgs::PointField::INT16:
        return load(std::int16_t{});
      case sensor_msgs::PointField::UINT16:
        return load(std::uint16_t{});
      case sensor_msgs::PointField::INT32:
        return load(std::int32_t{});
      case sensor_msgs::PointField::UINT32:
        return load(std::uint32_t{});
      case sensor_msgs::PointField::FLOAT32:
        return load(float{});
      default:
        return load(double{});
    }
  }
};

}  // namespace

ros::Time to_ros_time(double stamp) {
  ros::Time t;
  t.fromSec(std::max(0.0, stamp));
  return t;
}

LaserScan from_ros(const sensor_msgs::LaserScan& msg) {
  LaserScan s;
  s.stamp = msg.header.stamp.toSec();
  s.frame_id = msg.header.frame_id;
  s.angle_min = msg.angle_min;
  s.angle_increment = msg.angle_increment;
  s.time_increment = msg.time_increment;
  s.scan_time = msg.scan_time;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  s.ranges = msg.ranges;
  s.intensities = msg.intensities;
  return s;
}

Expected<PointCloudFrame> from_ros(const sensor_msgs::PointCloud2& msg, std::size_t* dropped) {
  if (msg.is_bigendian) return Error{"big-endian PointCloud2 is not supported"};
  const std::size_t n = static_cast<std::size_t>(msg.width) * msg.height;
  if (n > 0 && (msg.point_step == 0 || msg.row_step < msg.width * std::size_t{msg.point_step} ||
                msg.data.size() < std::size_t{msg.row_step} * msg.height)) {
    return Error{"PointCloud2 sizes disagree (width " + std::to_string(msg.width) + ", height " +
                 std::to_string(msg.height) + ", point_step " + std::to_string(msg.point_step) +
                 ", " + std::to_string(msg.data.size()) + " data bytes)"};
  }
  PointCloudFrame frame;
  frame.stamp = msg.header.stamp.toSec();
  frame.frame_id = msg.header.frame_id;
  std::map<std::string, FieldReader> fields;
  for (const auto& f : msg.fields) {
    const std::size_t size = FieldReader::size_of(f.datatype);
    if (size == 0 || f.offset + size > msg.point_step) {
      return Error{"PointCloud2 field '" + f.name + "' lies outside the point"};
    }
    if (is_colour_field(f.name) && !is_packed_colour(f.datatype, f.count)) {
      // Reading such a field as colour would give wrong colours, and skipping it would drop
      // colour the publisher meant to send without a word: the message is refused instead.
      return Error{"PointCloud2 field '" + f.name + "' (datatype " + std::to_string(f.datatype) +
                   ", count " + std::to_string(f.count) +
                   ") is not one packed 0x00RRGGBB colour (FLOAT32, UINT32 or INT32, count 1)"};
    }
    fields[f.name] = FieldReader{f.offset, f.datatype};
    frame.fields.push_back(f.name);
  }
  for (const char* axis : {"x", "y", "z"}) {
    if (!fields.count(axis)) return Error{std::string("PointCloud2 has no '") + axis + "' field"};
  }
  auto find = [&](std::initializer_list<const char*> names) -> std::optional<FieldReader> {
    for (const char* name : names) {
      if (auto it = fields.find(name); it != fields.end()) return it->second;
    }
    return std::nullopt;
  };
  const auto intensity = find({"intensity", "reflectance", "i"});
  const auto ring = find({"ring", "laser_id"});
  const auto time = find({"time", "t", "timestamp"});
  const auto time_sec = find({"time_sec"}), time_nsec = find({"time_nsec"});
  const auto label = find({"label"}), instance = find({"plant_id", "instance"});
  const auto colour = find({"rgb", "rgba"});
  const bool time_is_ns = time && time->datatype != sensor_msgs::PointField::FLOAT32 &&
                          time->datatype != sensor_msgs::PointField::FLOAT64;
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(n);
  std::vector<double> times;
  times.reserve(n);
  if (label) frame.labels.reserve(n);
  if (instance) frame.instances.reserve(n);
  if (colour) frame.rgb.reserve(n);
  std::size_t bad = 0;
  const FieldReader fx = fields["x"], fy = fields["y"], fz = fields["z"];
  for (std::uint32_t row = 0; row < msg.height; ++row) {
    for (std::uint32_t col = 0; col < msg.width; ++col) {
      const std::uint8_t* p =
          msg.data.data() + std::size_t{row} * msg.row_step + std::size_t{col} * msg.point_step;
      PointXYZIRT q;
      q.x = static_cast<float>(fx.read(p));
      q.y = static_cast<float>(fy.read(p));
      q.z = static_cast<float>(fz.read(p));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
        ++bad;
        continue;
      }
      q.intensity = intensity ? static_cast<float>(intensity->read(p)) : 0.0f;
      q.ring = ring ? static_cast<std::uint16_t>(std::clamp(ring->read(p), 0.0, 65535.0)) : 0;
      double t = 0.0;
      if (time) t = time->read(p) * (time_is_ns ? 1e-9 : 1.0);
      if (time_sec) t = time_sec->read(p) + (time_nsec ? time_nsec->read(p) * 1e-9 : 0.0);
      times.push_back(t);
      cloud->push_back(q);
      if (label) frame.labels.push_back(static_cast<std::uint8_t>(label->read(p)));
      if (instance) frame.instances.push_back(static_cast<std::uint32_t>(instance->read(p)));
      if (colour) frame.rgb.push_back(unpack_colour(p + colour->offset));
    }
  }
  if (!times.empty()) {  // time since the earliest point, in double before narrowing
    const double t0 = *std::min_element(times.begin(), times.end());
    for (std::size_t i = 0; i < times.size(); ++i) {
      (*cloud)[i].time = static_cast<float>(times[i] - t0);
    }
  }
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  frame.cloud = cloud;
  if (dropped) *dropped = bad;
  return frame;
}

Odometry from_ros(const nav_msgs::Odometry& msg) {
  Odometry o;
  o.stamp = msg.header.stamp.toSec();
  o.frame_id = msg.header.frame_id;
  o.child_frame_id = msg.child_frame_id;
  const auto& p = msg.pose.pose.position;
  o.position = {p.x, p.y, p.z};
  o.orientation = quat(msg.pose.pose.orientation);
  o.linear_velocity = vec(msg.twist.twist.linear);
  o.angular_velocity = vec(msg.twist.twist.angular);
  std::copy(msg.pose.covariance.begin(), msg.pose.covariance.end(), o.pose_covariance.begin());
  std::copy(msg.twist.covariance.begin(), msg.twist.covariance.end(), o.twist_covariance.begin());
  return o;
}

Imu from_ros(const sensor_msgs::Imu& msg) {
  Imu m;
  m.stamp = msg.header.stamp.toSec();
  m.frame_id = msg.header.frame_id;
  m.orientation = quat(msg.orientation);
  m.angular_velocity = vec(msg.angular_velocity);
  m.linear_acceleration = vec(msg.linear_acceleration);
  std::copy(msg.orientation_covariance.begin(), msg.orientation_covariance.end(),
            m.orientation_covariance.begin());
  std::copy(msg.angular_velocity_covariance.begin(), msg.angular_velocity_covariance.end(),
            m.angular_velocity_covariance.begin());
  std::copy(msg.linear_acceleration_covariance.begin(), msg.linear_acceleration_covariance.end(),
            m.linear_acceleration_covariance.begin());
  return m;
}

GnssFix from_ros(const sensor_msgs::NavSatFix& msg) {
  GnssFix f;
  f.stamp = msg.header.stamp.toSec();
  f.frame_id = msg.header.frame_id;
  f.status = msg.status.status;
  f.service = msg.status.service;
  f.latitude = msg.latitude;
  f.longitude = msg.longitude;
  f.altitude = msg.altitude;
  std::copy(msg.position_covariance.begin(), msg.position_covariance.end(),
            f.position_covariance.begin());
  f.covariance_type = msg.position_covariance_type;
  return f;
}

StampedTransform from_ros(const geometry_msgs::TransformStamped& msg) {
  StampedTransform t;
  t.stamp = msg.header.stamp.toSec();
  t.parent = msg.header.frame_id;
  t.child = msg.child_frame_id;
  // tf2 frame names may carry a leading '/' (tf1 style); lookups use the bare name.
  for (auto* name : {&t.parent, &t.child}) {
    if (!name->empty() && name->front() == '/') name->erase(0, 1);
  }
  t.T_parent_child.linear() = quat(msg.transform.rotation).toRotationMatrix();
  t.T_parent_child.translation() = vec(msg.transform.translation);
  return t;
}

sensor_msgs::LaserScan to_ros(const LaserScan& s) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = to_ros_time(s.stamp);
  msg.header.frame_id = s.frame_id;
  msg.angle_min = static_cast<float>(s.angle_min);
  msg.angle_max = static_cast<float>(s.angle_max());
  msg.angle_increment = static_cast<float>(s.angle_increment);
  msg.time_increment = static_cast<float>(s.time_increment);
  msg.scan_time = static_cast<float>(s.scan_time);
  msg.range_min = static_cast<float>(s.range_min);
  msg.range_max = static_cast<float>(s.range_max);
  msg.ranges = s.ranges;
  msg.intensities = s.intensities;
  return msg;
}

sensor_msgs::PointCloud2 to_ros(const PointCloudFrame& frame) {
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp = to_ros_time(frame.stamp);
  msg.header.frame_id = frame.frame_id;
  auto add = [&msg](const char* name, std::uint32_t offset, std::uint8_t type) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    msg.fields.push_back(f);
  };
  using PF = sensor_msgs::PointField;
  add("x", 0, PF::FLOAT32);
  add("y", 4, PF::FLOAT32);
  add("z", 8, PF::FLOAT32);
  add("intensity", 12, PF::FLOAT32);
  add("ring", 16, PF::UINT16);
  add("time", 18, PF::FLOAT32);
  msg.point_step = 22;
  const std::size_t n = frame.cloud ? frame.cloud->size() : 0;
  // Ground-truth labels only when there is one per point (the writer checks the sizes).
  const bool labels = !frame.labels.empty() && frame.labels.size() == n;
  const bool instances = !frame.instances.empty() && frame.instances.size() == n;
  const std::uint32_t label_at = msg.point_step;
  if (labels) add("label", msg.point_step++, PF::UINT8);
  const std::uint32_t instance_at = msg.point_step;
  if (instances) {
    add("plant_id", instance_at, PF::UINT32);
    msg.point_step += 4;
  }
  const std::uint32_t rgb_at = msg.point_step;
  if (frame.has_rgb()) {
    add("rgb", rgb_at, PF::FLOAT32);  // PCL's packed 0x00RRGGBB, as RViz and PCL read it
    msg.point_step += 4;
  }
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(n);
  msg.row_step = msg.point_step * msg.width;
  msg.is_bigendian = false;
  msg.is_dense = true;
  msg.data.resize(msg.row_step);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = (*frame.cloud)[i];
    std::uint8_t* d = msg.data.data() + i * msg.point_step;
    std::memcpy(d, &p.x, 4);
    std::memcpy(d + 4, &p.y, 4);
    std::memcpy(d + 8, &p.z, 4);
    std::memcpy(d + 12, &p.intensity, 4);
    std::memcpy(d + 16, &p.ring, 2);
    std::memcpy(d + 18, &p.time, 4);
    if (labels) d[label_at] = frame.labels[i];
    if (instances) std::memcpy(d + instance_at, &frame.instances[i], 4);
    if (frame.has_rgb()) pack_colour(frame.rgb[i], d + rgb_at);
  }
  return msg;
}

nav_msgs::Odometry to_ros(const Odometry& o) {
  nav_msgs::Odometry msg;
  msg.header.stamp = to_ros_time(o.stamp);
  msg.header.frame_id = o.frame_id;
  msg.child_frame_id = o.child_frame_id;
  msg.pose.pose.position.x = o.position.x();
  msg.pose.pose.position.y = o.position.y();
  msg.pose.pose.position.z = o.position.z();
  msg.pose.pose.orientation = quat(o.orientation);
  msg.twist.twist.linear = vec(o.linear_velocity);
  msg.twist.twist.angular = vec(o.angular_velocity);
  std::copy(o.pose_covariance.begin(), o.pose_covariance.end(), msg.pose.covariance.begin());
  std::copy(o.twist_covariance.begin(), o.twist_covariance.end(), msg.twist.covariance.begin());
  return msg;
}

geometry_msgs::TransformStamped to_ros(const StampedTransform& t) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = to_ros_time(t.stamp);
  msg.header.frame_id = t.parent;
  msg.child_frame_id = t.child;
  msg.transform.translation = vec(Eigen::Vector3d(t.T_parent_child.translation()));
  msg.transform.rotation = quat(Eigen::Quaterniond(t.T_parent_child.rotation()));
  return msg;
}

}  // namespace agrimap::io::ros1
