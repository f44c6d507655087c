// Writes an MCAP file through agrimap's writer and, beside it, the values it holds as JSON
// (taken from the model objects, not from our encoder), for the independent decoders of
// check.mjs. Usage: mcap_js_write_fixture OUT_DIR
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>

#include "io/ros2/mcap_writer.h"

namespace {

using agrimap::StampedTransform;
using nlohmann::json;

// Stamps are multiples of 1/8 s: exact in binary, so sec/nanosec are unambiguous.
json stamp(double t) {
  const double sec = std::floor(t);
  return {{"sec", static_cast<std::int64_t>(sec)},
          {"nanosec", static_cast<std::int64_t>(std::llround((t - sec) * 1e9))}};
}

json number(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json transform_json(const StampedTransform& t) {
  const Eigen::Quaterniond q(t.T_parent_child.rotation());
  const Eigen::Vector3d p = t.T_parent_child.translation();
  return {{"stamp", stamp(t.stamp)},
          {"parent", t.parent},
          {"child", t.child},
          {"translation", {p.x(), p.y(), p.z()}},
          {"rotation", {q.x(), q.y(), q.z(), q.w()}}};
}

StampedTransform transform(double t, const std::string& parent, const std::string& child, double x,
                           double yaw) {
  StampedTransform s;
  s.stamp = t;
  s.parent = parent;
  s.child = child;
  s.T_parent_child =
      Eigen::Translation3d(x, -1.0, 0.25) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mcap_js_write_fixture OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  agrimap::io::Ros1BagContent c;
  json expected;
  const double t0 = 1700000000.0;
  for (int i = 0; i < 40; ++i) {
    agrimap::LaserScan s;
    s.stamp = t0 + 0.125 * i;
    s.frame_id = "laser";
    s.angle_min = -2.0;
    s.angle_increment = 0.0078125;
    s.range_min = 0.05;
    s.range_max = 25.0;
    for (int k = 0; k < 512; ++k)
      s.ranges.push_back(0.5f + 0.01f * static_cast<float>((k * 7 + i) % 100));
    s.ranges[3] = std::numeric_limits<float>::infinity();
    s.ranges[4] = -std::numeric_limits<float>::infinity();
    s.ranges[5] = std::numeric_limits<float>::quiet_NaN();
    c.scans["/scan"].push_back(s);
    json ranges = json::array();
    for (float r : s.ranges) ranges.push_back(number(r));
    expected["scans"].push_back({{"stamp", stamp(s.stamp)},
                                 {"frame_id", s.frame_id},
                                 {"angle_min", s.angle_min},
                                 {"angle_increment", s.angle_increment},
                                 {"range_max", s.range_max},
                                 {"ranges", ranges}});
    agrimap::Odometry o;
    o.stamp = t0 + 0.125 * i + 0.0625;
    o.position = {0.5 * i, 0.25 * i, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * i, Eigen::Vector3d::UnitZ()));
    o.linear_velocity = {4.0, 0.0, 0.0};
    o.pose_covariance[0] = 0.01 * (i + 1);
    c.odometry["/wheel/odom"].push_back(o);
    expected["odometry"].push_back(
        {{"stamp", stamp(o.stamp)},
         {"frame_id", o.frame_id},
         {"child_frame_id", o.child_frame_id},
         {"position", {o.position.x(), o.position.y(), o.position.z()}},
         {"orientation",
          {o.orientation.x(), o.orientation.y(), o.orientation.z(), o.orientation.w()}},
         {"covariance0", o.pose_covariance[0]},
         {"linear_x", o.linear_velocity.x()}});
  }
  for (int i = 0; i < 4; ++i) {
    auto cloud = std::make_shared<agrimap::Cloud>();
    json points = json::array();
    for (int k = 0; k < 2000; ++k) {
      agrimap::PointXYZIRT p;
      p.x = 0.25f * static_cast<float>(k % 40);
      p.y = 0.5f * static_cast<float>(k / 40);
      p.z = static_cast<float>(i);
      p.intensity = static_cast<float>(k % 11);
      p.ring = static_cast<std::uint16_t>(k % 32);
      p.time = 0.0f;
      cloud->push_back(p);
      if (k < 50) points.push_back({p.x, p.y, p.z, p.intensity, p.ring});
    }
    agrimap::PointCloudFrame f;
    f.stamp = t0 + i;
    f.frame_id = "velodyne";
    f.cloud = cloud;
    c.clouds["/velodyne_points"].push_back(f);
    expected["clouds"].push_back({{"stamp", stamp(f.stamp)},
                                  {"frame_id", f.frame_id},
                                  {"width", cloud->size()},
                                  {"first_points", points}});
  }
  c.tf = {transform(t0, "odom", "base_link", 0.0, 0.0),
          transform(t0 + 1.0, "odom", "base_link", 1.5, 0.25),
          transform(t0 + 2.0, "odom", "base_link", 3.0, 0.5)};
  c.tf_static = {transform(t0, "base_link", "laser", 0.3, 0.0),
                 transform(t0, "base_link", "velodyne", 0.1, 3.14159)};
  for (const auto& t : c.tf) expected["tf"].push_back(transform_json(t));
  for (const auto& t : c.tf_static) expected["tf_static"].push_back(transform_json(t));
  expected["topics"] = {
      {"/scan", {{"type", "sensor_msgs/msg/LaserScan"}, {"count", 40}}},
      {"/wheel/odom", {{"type", "nav_msgs/msg/Odometry"}, {"count", 40}}},
      {"/velodyne_points", {{"type", "sensor_msgs/msg/PointCloud2"}, {"count", 4}}},
      {"/tf", {{"type", "tf2_msgs/msg/TFMessage"}, {"count", 3}}},
      {"/tf_static", {{"type", "tf2_msgs/msg/TFMessage"}, {"count", 1}}}};
  agrimap::io::McapWriteOptions options;
  options.compression = "zstd";
  options.chunk_size = 64 * 1024;  // several chunks
  expected["compression"] = options.compression;
  auto st = agrimap::io::write_mcap(dir + "/agrimap.mcap", c, options);
  if (!st.ok()) {
    std::cerr << st.error() << "\n";
    return 1;
  }
  std::ofstream(dir + "/expected.json") << expected.dump(1) << "\n";
  return 0;
}
