#include "io/ros1/rosbag_dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "io/io_test_util.h"
#include "model/cloud.h"
#include "model/laser_scan.h"
#include "model/odometry.h"

namespace agrimap::io {
namespace {

using test::shared_data;

const StreamInfo* find(const std::vector<StreamInfo>& streams, const std::string& name) {
  for (const auto& s : streams) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

TEST(RosBag, CcnyBagWithWrongIndexLengthsReads360ScansOf681Beams) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("bags/ccny_laser_scan_matcher_demo.bag"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_EQ((*ds)->format(), "ros1-bag");
  const auto streams = (*ds)->streams();
  ASSERT_EQ(streams.size(), 1u);
  EXPECT_EQ(streams[0].name, "/scan");
  EXPECT_EQ(streams[0].type, "LaserScan");
  EXPECT_EQ(streams[0].count, 360u);
  EXPECT_NEAR(streams[0].last_stamp - streams[0].first_stamp, 35.8, 0.05);
  pipeline::Context ctx;
  for (std::size_t i : {std::size_t{0}, std::size_t{180}, std::size_t{359}}) {
    auto p = (*ds)->read("/scan", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* scan = p->get<LaserScan>();
    ASSERT_NE(scan, nullptr);
    EXPECT_EQ(scan->size(), 681u);
    EXPECT_NEAR(scan->range_max, 5.6, 1e-6);
  }
  auto first = (*ds)->read("/scan", 0, ctx);
  const auto* scan = first->get<LaserScan>();
  EXPECT_EQ(scan->frame_id, "/laser");  // python3-rosbag: same frame, range, angles
  EXPECT_FLOAT_EQ(scan->ranges[340], 0.942f);
  EXPECT_NEAR(scan->angle_min, -2.0862138, 1e-6);
  EXPECT_NEAR(scan->angle_increment, 0.0061359233, 1e-9);
  EXPECT_NEAR(scan->stamp, 1282836370.9708765, 1e-6);
  // Its scanner's invalid (NaN) readings recur on every scan: at most one warning for the stream.
  EXPECT_LE(ctx.warnings().size(), 1u);
  EXPECT_FALSE((*ds)->read("/scan", 360, ctx).ok());
  EXPECT_FALSE((*ds)->read("/nothing", 0, ctx).ok());
}

TEST(RosBag, Bz2BagListsFixOdometryImu) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("bags/robot_localization_test1.bag"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  const auto streams = (*ds)->streams();
  const auto* fix = find(streams, "/fix");
  const auto* odom = find(streams, "/husky_velocity_controller/odom");
  const auto* imu = find(streams, "/imu/data");
  ASSERT_TRUE(fix && odom && imu);
  EXPECT_EQ(fix->type, "NavSatFix");
  EXPECT_EQ(fix->count, 989u);
  EXPECT_EQ(odom->type, "Odometry");
  EXPECT_EQ(odom->count, 3952u);
  EXPECT_EQ(imu->type, "Imu");
  EXPECT_EQ(imu->count, 11865u);
  EXPECT_NEAR(imu->last_stamp - imu->first_stamp, 395.0, 1.0);
  EXPECT_NEAR((imu->count - 1) / (imu->last_stamp - imu->first_stamp), 30.0, 0.1);
  pipeline::Context ctx;
  auto f = (*ds)->read("/fix", 0, ctx);
  ASSERT_TRUE(f.ok()) << f.error();
  ASSERT_NE(f->get<GnssFix>(), nullptr);
  EXPECT_NEAR(f->get<GnssFix>()->latitude, 42.375812, 1e-9);
  EXPECT_NEAR(f->get<GnssFix>()->longitude, -71.147394667, 1e-8);
  auto o = (*ds)->read("/husky_velocity_controller/odom", 0, ctx);
  ASSERT_TRUE(o.ok()) << o.error();
  EXPECT_NEAR(o->get<Odometry>()->position.x(), 8.2515628, 1e-6);
  EXPECT_EQ(o->get<Odometry>()->child_frame_id, "base_link");
  auto m = (*ds)->read("/imu/data", 11864, ctx);
  ASSERT_TRUE(m.ok()) << m.error();
  auto m0 = (*ds)->read("/imu/data", 0, ctx);
  EXPECT_NEAR(m0->get<Imu>()->linear_acceleration.z(), 0.205931, 1e-6);
  EXPECT_EQ(m0->get<Imu>()->frame_id, "imu_link");
}

TEST(RosBag, Lz4BagReadsFiveCloudsFirstOf35707Points) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("bags/embag_test.bag"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  const auto streams = (*ds)->streams();
  const auto* clouds = find(streams, "/luminar_pointcloud");
  ASSERT_NE(clouds, nullptr);
  EXPECT_EQ(clouds->type, "PointCloud2");
  EXPECT_EQ(clouds->count, 5u);
  ASSERT_NE(find(streams, "/base_scan"), nullptr);
  EXPECT_EQ(find(streams, "/base_scan")->type, "LaserScan");
  EXPECT_EQ(find(streams, "/base_pose_ground_truth")->type, "Odometry");
  pipeline::Context ctx;
  // The README's 35,707 is the first cloud; python3-rosbag gives these widths for all five
  // (height 1, no non-finite points).
  const std::size_t widths[] = {35707, 36055, 36267, 36457, 36336};
  for (std::size_t i = 0; i < 5; ++i) {
    auto p = (*ds)->read("/luminar_pointcloud", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* frame = p->get<PointCloudFrame>();
    ASSERT_NE(frame, nullptr);
    EXPECT_EQ(frame->cloud->size(), widths[i]);
    EXPECT_EQ(frame->frame_id, "luminar_lidar");
    EXPECT_TRUE(frame->has_field("time_sec"));
    EXPECT_TRUE(frame->has_field("laser_id"));
    float max_time = 0;
    for (const auto& q : *frame->cloud) max_time = std::max(max_time, q.time);
    EXPECT_GT(max_time, 0.0f);  // per-point time from time_sec + time_nsec
    EXPECT_LT(max_time, 0.2f);  // within one 10 Hz sweep
  }
  auto scan = (*ds)->read("/base_scan", 0, ctx);
  ASSERT_TRUE(scan.ok()) << scan.error();
  EXPECT_EQ(scan->get<LaserScan>()->size(), 90u);
}

TEST(RosBag, WrongStreamTypeForAnInputIsAClearError) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("bags/ccny_laser_scan_matcher_demo.bag"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  pipeline::PipelineDef def;
  def.id = "test";
  def.inputs.push_back({"cloud", "PointCloud2", false, ""});
  auto bound = make_frame_source(*ds, def, {{"cloud", "/scan"}});
  ASSERT_FALSE(bound.ok());
  EXPECT_NE(bound.error().find("LaserScan"), std::string::npos) << bound.error();
  auto unbound = make_frame_source(*ds, def);
  ASSERT_FALSE(unbound.ok());
  EXPECT_NE(unbound.error().find("no PointCloud2 stream"), std::string::npos) << unbound.error();
  def.inputs[0] = {"scan", "LaserScan", false, ""};
  auto ok = make_frame_source(*ds, def);
  ASSERT_TRUE(ok.ok()) << ok.error();
  EXPECT_EQ((*ok)->size(), 360u);
}

TEST(RosBag, TruncatedAndBitFlippedBagsNeverCrash) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string bytes = test::read_bytes(shared_data("bags/ccny_laser_scan_matcher_demo.bag"));
  ASSERT_GT(bytes.size(), 100000u);
  const std::string dir = test::temp_dir("rosbag");
  for (double fraction : {0.0, 0.001, 0.5, 0.999}) {
    const auto path = test::write_bytes(dir + "/truncated.bag",
                                        bytes.substr(0, std::size_t(fraction * bytes.size())));
    auto ds = open_dataset(path);
    ASSERT_FALSE(ds.ok()) << fraction;
    EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
  }
  // Flips in message data: open succeeds, each read gives a product or a clear error.
  std::string flipped = bytes;
  for (std::size_t at = 5000; at < bytes.size() * 9 / 10; at += 7919) flipped[at] ^= 0x5a;
  const auto path = test::write_bytes(dir + "/flipped.bag", flipped);
  auto ds = open_dataset(path);
  if (ds.ok()) {
    pipeline::Context ctx;
    std::size_t good = 0, bad = 0;
    for (const auto& s : (*ds)->streams()) {
      for (std::size_t i = 0; i < s.count; ++i) {
        auto p = (*ds)->read(s.name, i, ctx);
        (p.ok() ? good : bad) += 1;
        if (!p.ok()) {
          EXPECT_NE(p.error().find(path), std::string::npos) << p.error();
        }
      }
    }
    EXPECT_EQ(good + bad, 360u);
  } else {
    EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
  }
  // Flips anywhere in an lz4 bag (chunks, index, connection records), several seeds.
  const std::string lz4 = test::read_bytes(shared_data("bags/embag_test.bag"));
  std::uint32_t seed = 12345;
  auto next = [&seed]() { return seed = seed * 1664525u + 1013904223u; };
  for (int trial = 0; trial < 20; ++trial) {
    std::string b = lz4;
    for (int k = 0; k < 3; ++k) b[next() % b.size()] ^= static_cast<char>(1 + next() % 255);
    const auto p = test::write_bytes(dir + "/lz4_flipped.bag", b);
    auto d = open_dataset(p);
    if (!d.ok()) {
      EXPECT_NE(d.error().find(p), std::string::npos) << d.error();
      continue;
    }
    pipeline::Context ctx;
    for (const auto& s : (*d)->streams()) {
      for (std::size_t i = 0; i < s.count; ++i) {
        auto m = (*d)->read(s.name, i, ctx);
        if (!m.ok()) {
          EXPECT_NE(m.error().find(p), std::string::npos) << m.error();
        }
      }
    }
  }
  // Not a bag at all.
  auto junk = open_dataset(test::write_bytes(dir + "/junk.bag", "#ROSBAG V2.0\nnonsense"));
  EXPECT_FALSE(junk.ok());
  std::filesystem::remove_all(dir);
}

// The bz2 and lz4 bags: cut anywhere, or with flipped bytes inside compressed chunks, they give
// an error naming the file, per-message errors, or values; never a crash.
TEST(RosBag, TruncatedAndBitFlippedCompressedBagsNeverCrash) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = test::temp_dir("rosbag_compressed");
  for (const char* name : {"robot_localization_test1.bag", "embag_test.bag"}) {
    SCOPED_TRACE(name);
    const std::string bytes = test::read_bytes(shared_data(std::string("bags/") + name));
    for (double fraction : {0.001, 0.3, 0.7, 0.999}) {
      const auto path = test::write_bytes(
          dir + "/cut.bag", bytes.substr(0, static_cast<std::size_t>(fraction * bytes.size())));
      auto ds = open_dataset(path);
      ASSERT_FALSE(ds.ok()) << fraction;
      EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
    }
    std::string flipped = bytes;
    for (std::size_t at = 20000; at < bytes.size() * 9 / 10; at += 104729) flipped[at] ^= 0x21;
    const auto path = test::write_bytes(dir + "/flipped.bag", flipped);
    auto ds = open_dataset(path);
    if (!ds.ok()) {
      EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
      continue;
    }
    pipeline::Context ctx;
    for (const auto& s : (*ds)->streams()) {
      for (std::size_t i = 0; i < s.count && s.readable; i += 7) {
        auto p = (*ds)->read(s.name, i, ctx);
        if (!p.ok()) {
          EXPECT_NE(p.error().find(path), std::string::npos) << p.error();
        }
      }
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::io
