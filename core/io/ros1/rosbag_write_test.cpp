// Round trips through Debian's python3-rosbag, an independent reader and writer. Python's
// rosbag builds message classes from the definitions stored in the bag (genpy.dynamic), so no
// python3-*-msgs package is needed.
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "io/export.h"
#include "io/io_test_util.h"
#include "io/ros1/rosbag_dataset.h"
#include "io/ros1/rosbag_writer.h"

namespace agrimap::io {
namespace {

bool have_python_rosbag() {
  return std::system("/usr/bin/python3 -c 'import rosbag' > /dev/null 2>&1") == 0;
}

// Runs a Python script and returns its stdout.
std::string run_python(const std::string& dir, const std::string& script) {
  const std::string file = test::write_bytes(dir + "/script.py", script);
  std::string out;
  FILE* p = ::popen(("/usr/bin/python3 " + file + " 2>/dev/null").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

Ros1BagContent sample_content() {
  Ros1BagContent c;
  for (int i = 0; i < 3; ++i) {
    LaserScan s;
    s.stamp = 100.0 + 0.1 * i;
    s.frame_id = "laser";
    s.angle_min = -1.5;
    s.angle_increment = 0.01;
    s.range_min = 0.1;
    s.range_max = 30.0;
    s.ranges = {1.0f + static_cast<float>(i), std::numeric_limits<float>::infinity(),
                std::numeric_limits<float>::quiet_NaN(), 2.5f};
    c.scans["/scan"].push_back(s);
    Odometry o;
    o.stamp = 100.0 + 0.1 * i;
    o.position = {0.5 * i, 0.0, 0.0};
    c.odometry["/odom"].push_back(o);
  }
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 10; ++i) {
    PointXYZIRT p;
    p.x = static_cast<float>(i);
    p.y = 1.0f;
    p.z = -1.0f;
    p.intensity = 7.0f;
    p.ring = static_cast<std::uint16_t>(i % 4);
    p.time = 0.01f * static_cast<float>(i);
    cloud->push_back(p);
  }
  c.clouds["/points"].push_back({100.05, "lidar", cloud, {"x", "y", "z"}});
  for (int i = 0; i < 10; ++i) {
    c.clouds["/points"].back().rgb.push_back({static_cast<std::uint8_t>(250 - i), 0, 9});
  }
  StampedTransform a{100.0, "odom", "base_link", Eigen::Isometry3d::Identity()};
  StampedTransform b = a;
  b.stamp = 101.0;
  b.T_parent_child.translation().x() = 2.0;
  c.tf = {a, b};
  StampedTransform laser{100.0, "base_link", "laser", Eigen::Isometry3d::Identity()};
  laser.T_parent_child.translation().z() = 0.3;
  c.tf_static = {laser};
  return c;
}

class RosBagWrite : public ::testing::TestWithParam<BagCompression> {};

TEST_P(RosBagWrite, PythonRosbagReadsWhatWeWriteAndSoDoWe) {
  const std::string dir = test::temp_dir("bagwrite");
  const std::string path = dir + "/out.bag";
  ASSERT_TRUE(write_ros1_bag(path, sample_content(), GetParam()).ok());
  // Ours.
  auto ds = RosBagDataset::open(path);
  ASSERT_TRUE(ds.ok()) << ds.error();
  pipeline::Context ctx;
  auto scan = (*ds)->read("/scan", 2, ctx);
  ASSERT_TRUE(scan.ok()) << scan.error();
  EXPECT_FLOAT_EQ(scan->get<LaserScan>()->ranges[0], 3.0f);
  EXPECT_TRUE(std::isinf(scan->get<LaserScan>()->ranges[1]));
  EXPECT_TRUE(std::isnan(scan->get<LaserScan>()->ranges[2]));
  // The NaN range is reported (REP 117: invalid; +inf is a valid "no return"), once per stream.
  ASSERT_TRUE((*ds)->read("/scan", 1, ctx).ok());
  ASSERT_EQ(ctx.warnings().size(), 1u);
  EXPECT_NE(ctx.warnings()[0].message.find("/scan #2: 1 of"), std::string::npos)
      << ctx.warnings()[0].message;
  auto cloud = (*ds)->read("/points", 0, ctx);
  ASSERT_TRUE(cloud.ok()) << cloud.error();
  EXPECT_EQ(cloud->get<PointCloudFrame>()->cloud->size(), 10u);
  EXPECT_EQ((*cloud->get<PointCloudFrame>()->cloud)[3].ring, 3);
  EXPECT_EQ(cloud->get<PointCloudFrame>()->rgb, sample_content().clouds.at("/points")[0].rgb);
  auto tf = (*ds)->read("/tf", 0, ctx);
  ASSERT_TRUE(tf.ok()) << tf.error();
  auto T = tf->get<TransformTree>()->lookup("odom", "laser", 100.5);
  ASSERT_TRUE(T.ok()) << T.error();
  EXPECT_NEAR(T->translation().x(), 1.0, 1e-9);
  EXPECT_NEAR(T->translation().z(), 0.3, 1e-9);
  // Python's.
  if (!have_python_rosbag()) GTEST_SKIP() << "python3-rosbag is not installed";
  const std::string out = run_python(dir, R"(
import json, math, rosbag, struct
b = rosbag.Bag(')" + path + R"(')
info = b.get_type_and_topic_info().topics
res = {t: [v.msg_type, v.message_count] for t, v in info.items()}
for topic, m, t in b.read_messages():
    if topic == '/scan': res['range0'] = m.ranges[0]; res['inf'] = math.isinf(m.ranges[1])
    if topic == '/points':
        res['width'] = m.width; res['fields'] = [f.name for f in m.fields]
        at = [f.offset for f in m.fields if f.name == 'rgb'][0]
        res['rgb3'] = struct.unpack_from('<I', m.data, 3 * m.point_step + at)[0]
    if topic == '/odom': res['odom_x'] = m.pose.pose.position.x
    if topic == '/tf_static': res['static'] = m.transforms[0].child_frame_id
print(json.dumps(res))
)");
  auto j = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "python output: " << out;
  EXPECT_EQ(j["/scan"][0], "sensor_msgs/LaserScan");
  EXPECT_EQ(j["/scan"][1], 3);
  EXPECT_EQ(j["/points"][0], "sensor_msgs/PointCloud2");
  EXPECT_EQ(j["/odom"][1], 3);
  EXPECT_EQ(j["/tf"][0], "tf2_msgs/TFMessage");
  EXPECT_EQ(j["/tf"][1], 2);
  EXPECT_DOUBLE_EQ(j["range0"].get<double>(), 3.0);
  EXPECT_TRUE(j["inf"].get<bool>());
  EXPECT_EQ(j["width"], 10);
  EXPECT_EQ(j["fields"].size(), 7u);        // x y z intensity ring time rgb
  EXPECT_EQ(j["rgb3"], (247u << 16) | 9u);  // point 3's colour (247, 0, 9), packed 0x00RRGGBB
  EXPECT_DOUBLE_EQ(j["odom_x"].get<double>(), 1.0);
  EXPECT_EQ(j["static"], "laser");
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Compressions, RosBagWrite,
                         ::testing::Values(BagCompression::kNone, BagCompression::kBz2,
                                           BagCompression::kLz4));

TEST(RosBagWrite, WeReadABagThatPythonRosbagWrites) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  if (!have_python_rosbag()) GTEST_SKIP() << "python3-rosbag is not installed";
  const std::string dir = test::temp_dir("pywrite");
  const std::string path = dir + "/py.bag";
  // Message classes from the definitions stored in the shared bags.
  run_python(dir, R"(
import rosbag, rospy, genpy.dynamic
def cls(bag, topic):
    for conn in rosbag.Bag(bag)._connections.values():
        if conn.topic == topic:
            return genpy.dynamic.generate_dynamic(conn.datatype, conn.msg_def)
d = ')" + test::shared_data("bags/") +
                      R"('
Scan = cls(d + 'ccny_laser_scan_matcher_demo.bag', '/scan')['sensor_msgs/LaserScan']
Odom = cls(d + 'robot_localization_test1.bag', '/husky_velocity_controller/odom')['nav_msgs/Odometry']
out = rosbag.Bag(')" + path +
                      R"(', 'w', compression='bz2')
for i in range(4):
    s = Scan(); s.header.stamp = rospy.Time(50, i * 100000000); s.header.frame_id = 'py_laser'
    s.angle_min = -1.0; s.angle_increment = 0.5; s.range_max = 10.0
    s.ranges = [1.5 + i, float('inf'), 2.0]
    out.write('/py_scan', s, s.header.stamp)
    o = Odom(); o.header.stamp = s.header.stamp; o.child_frame_id = 'py_base'
    o.pose.pose.position.y = 2.0 * i; o.pose.pose.orientation.w = 1.0
    out.write('/py_odom', o, o.header.stamp)
import struct
types = cls(d + 'embag_test.bag', '/luminar_pointcloud')
Cloud, F = types['sensor_msgs/PointCloud2'], types['sensor_msgs/PointField']
c = Cloud(); c.header.stamp = rospy.Time(50, 0); c.header.frame_id = 'os_sensor'
def field(name, offset, datatype):
    f = F(); f.name = name; f.offset = offset; f.datatype = datatype; f.count = 1; return f
# Ouster-like layout: float32 x y z, uint32 t [ns], uint16 ring, float32 intensity, padding.
c.fields = [field('x', 0, 7), field('y', 4, 7), field('z', 8, 7), field('t', 12, 6),
            field('ring', 16, 4), field('intensity', 20, 7)]
c.point_step = 32; c.height = 1; c.width = 3; c.row_step = 96; c.is_dense = False
pts = [(1.0, 2.0, 3.0, 1000, 5, 9.0), (float('nan'), 0.0, 0.0, 2000, 6, 1.0),
       (4.0, 5.0, 6.0, 50001000, 7, 3.0)]
c.data = b''.join(struct.pack('<fffIHxxf8x', *p) for p in pts)
out.write('/py_cloud', c, c.header.stamp)
out.close()
)");
  auto ds = open_dataset(path);
  ASSERT_TRUE(ds.ok()) << ds.error();
  const auto streams = (*ds)->streams();
  ASSERT_EQ(streams.size(), 3u);
  EXPECT_EQ(streams[0].name, "/py_cloud");
  EXPECT_EQ(streams[1].name, "/py_odom");
  EXPECT_EQ(streams[1].count, 4u);
  EXPECT_EQ(streams[2].type, "LaserScan");
  EXPECT_NEAR(streams[2].last_stamp, 50.3, 1e-9);
  pipeline::Context ctx;
  auto scan = (*ds)->read("/py_scan", 3, ctx);
  ASSERT_TRUE(scan.ok()) << scan.error();
  EXPECT_EQ(scan->get<LaserScan>()->frame_id, "py_laser");
  EXPECT_FLOAT_EQ(scan->get<LaserScan>()->ranges[0], 4.5f);
  auto odom = (*ds)->read("/py_odom", 2, ctx);
  ASSERT_TRUE(odom.ok()) << odom.error();
  EXPECT_DOUBLE_EQ(odom->get<Odometry>()->position.y(), 4.0);
  EXPECT_EQ(odom->get<Odometry>()->child_frame_id, "py_base");
  // Any field layout: uint32 t [ns] and uint16 ring; the NaN point is dropped with a warning.
  pipeline::Context cloud_ctx;
  auto cloud = (*ds)->read("/py_cloud", 0, cloud_ctx);
  ASSERT_TRUE(cloud.ok()) << cloud.error();
  const auto& pts = *cloud->get<PointCloudFrame>()->cloud;
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_FLOAT_EQ(pts[1].x, 4.0f);
  EXPECT_EQ(pts[1].ring, 7);
  EXPECT_FLOAT_EQ(pts[1].intensity, 3.0f);
  EXPECT_NEAR(pts[1].time, 0.05, 1e-7);  // (50001000 - 1000) ns after the first point
  EXPECT_EQ(cloud->get<PointCloudFrame>()->fields.size(), 6u);
  ASSERT_EQ(cloud_ctx.warnings().size(), 1u);
  EXPECT_NE(cloud_ctx.warnings()[0].message.find("dropped 1 non-finite"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(RosBagWrite, AFailedWriteLeavesTheOldFile) {
  const std::string dir = test::temp_dir("bagfail");
  const std::string path = test::write_bytes(dir + "/keep.bag", "old");
  Ros1BagContent bad;
  bad.clouds["/points"].push_back(PointCloudFrame{});  // no points array
  EXPECT_FALSE(write_ros1_bag(path, bad).ok());
  EXPECT_EQ(test::read_bytes(path), "old");
  EXPECT_FALSE(write_ros1_bag(dir + "/no/such/dir/x.bag", sample_content()).ok());
  std::filesystem::remove_all(dir);
}

TEST(RosBagWrite, ExportProductWritesALaserScanAsABag) {
  const std::string dir = test::temp_dir("export");
  auto scan = sample_content().scans["/scan"][1];
  auto path = export_product(pipeline::Product::make(scan, 1), "scan", dir);
  ASSERT_TRUE(path.ok()) << path.error();
  EXPECT_EQ(*path, dir + "/scan.bag");
  auto ds = open_dataset(*path);
  ASSERT_TRUE(ds.ok()) << ds.error();
  pipeline::Context ctx;
  auto back = (*ds)->read("/scan", 0, ctx);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_FLOAT_EQ(back->get<LaserScan>()->ranges[0], 2.0f);
  EXPECT_NEAR(back->get<LaserScan>()->stamp, 100.1, 1e-6);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::io
