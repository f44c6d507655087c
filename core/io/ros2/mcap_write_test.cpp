// The MCAP writer against our MCAP reader, and ROS 2 TF (/tf, /tf_static) from .mcap and .db3.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "io/io_test_util.h"
#include "io/ros2/mcap_writer.h"
#include "io/ros2/ros2_dataset.h"
#include "io/ros2/ros2_encode.h"
#include "model/laser_scan.h"

namespace agrimap::io {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

StampedTransform transform(double stamp, const std::string& parent, const std::string& child,
                           double x, double yaw) {
  StampedTransform t;
  t.stamp = stamp;
  t.parent = parent;
  t.child = child;
  t.T_parent_child =
      Eigen::Translation3d(x, 0.5, 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return t;
}

// Scans with non-finite ranges, clouds, odometry and both TF topics, at 10 Hz from t = 100 s.
Ros1BagContent sample_content() {
  Ros1BagContent c;
  for (int i = 0; i < 30; ++i) {
    LaserScan s;
    s.stamp = 100.0 + 0.1 * i;
    s.frame_id = "laser";
    s.angle_min = -1.5;
    s.angle_increment = 0.01;
    s.range_min = 0.1;
    s.range_max = 30.0;
    s.scan_time = 0.1;
    for (int k = 0; k < 300; ++k) s.ranges.push_back(1.0f + 0.001f * static_cast<float>(k + i));
    s.ranges[7] = kInf;
    s.ranges[8] = kNaN;
    s.intensities.assign(300, 5.0f);
    c.scans["/scan"].push_back(s);
    Odometry o;
    o.stamp = s.stamp + 0.05;
    o.position = {0.1 * i, -0.2 * i, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ()));
    o.linear_velocity = {1.0, 0.0, 0.0};
    o.pose_covariance[0] = 0.25;
    c.odometry["/odom"].push_back(o);
  }
  for (int i = 0; i < 3; ++i) {
    auto cloud = std::make_shared<Cloud>();
    for (int k = 0; k < 1000; ++k) {
      PointXYZIRT p;
      p.x = 0.01f * static_cast<float>(k);
      p.y = static_cast<float>(i);
      p.z = -1.0f;
      p.intensity = static_cast<float>(k % 7);
      p.ring = static_cast<std::uint16_t>(k % 16);
      p.time = 1e-4f * static_cast<float>(k);
      cloud->push_back(p);
    }
    PointCloudFrame f;
    f.stamp = 100.0 + i;
    f.frame_id = "velodyne";
    f.cloud = cloud;
    if (i == 1) {  // one coloured cloud: PointCloud2 `rgb` round trip
      for (int k = 0; k < 1000; ++k) {
        f.rgb.push_back({static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k / 4), 200});
      }
    }
    c.clouds["/points"].push_back(f);
  }
  c.tf = {transform(100.0, "odom", "base_link", 0.0, 0.0),
          transform(101.0, "odom", "base_link", 2.0, 0.2)};
  c.tf_static = {transform(100.0, "base_link", "laser", 0.3, 0.0)};
  return c;
}

void expect_sample_content(Dataset& ds, const Ros1BagContent& c) {
  const auto streams = ds.streams();
  ASSERT_EQ(streams.size(), 5u);
  std::map<std::string, StreamInfo> by_name;
  for (const auto& s : streams) by_name[s.name] = s;
  EXPECT_EQ(by_name["/scan"].type, "LaserScan");
  EXPECT_EQ(by_name["/scan"].count, 30u);
  EXPECT_EQ(by_name["/odom"].type, "Odometry");
  EXPECT_EQ(by_name["/points"].type, "PointCloud2");
  EXPECT_EQ(by_name["/points"].count, 3u);
  EXPECT_EQ(by_name["/tf"].type, "TF");
  EXPECT_EQ(by_name["/tf"].count, 2u);
  EXPECT_EQ(by_name["/tf_static"].count, 1u);
  for (const auto& s : streams) EXPECT_TRUE(s.readable) << s.name;
  EXPECT_DOUBLE_EQ(by_name["/scan"].first_stamp, 100.0);
  EXPECT_NEAR(by_name["/scan"].last_stamp, 102.9, 1e-9);
  pipeline::Context ctx;
  for (std::size_t i = 0; i < 30; ++i) {
    auto p = ds.read("/scan", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* s = p->get<LaserScan>();
    const auto& ref = c.scans.at("/scan")[i];
    ASSERT_EQ(s->ranges.size(), 300u);
    EXPECT_EQ(std::memcmp(s->ranges.data(), ref.ranges.data(), 300 * 4), 0) << i;  // NaN too
    EXPECT_EQ(s->frame_id, "laser");
    EXPECT_NEAR(s->stamp, ref.stamp, 1e-9);
    EXPECT_FLOAT_EQ(static_cast<float>(s->angle_increment), 0.01f);
    EXPECT_EQ(s->intensities, ref.intensities);
    auto o = ds.read("/odom", i, ctx);
    ASSERT_TRUE(o.ok()) << o.error();
    const auto* od = o->get<Odometry>();
    EXPECT_NEAR((od->position - c.odometry.at("/odom")[i].position).norm(), 0.0, 1e-12);
    EXPECT_NEAR(od->orientation.angularDistance(c.odometry.at("/odom")[i].orientation), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(od->pose_covariance[0], 0.25);
    EXPECT_EQ(od->child_frame_id, "base_link");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    auto p = ds.read("/points", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* f = p->get<PointCloudFrame>();
    ASSERT_EQ(f->cloud->size(), 1000u);
    EXPECT_EQ(f->frame_id, "velodyne");
    EXPECT_FLOAT_EQ((*f->cloud)[999].x, 9.99f);
    EXPECT_EQ((*f->cloud)[17].ring, 1);
    EXPECT_FLOAT_EQ((*f->cloud)[6].intensity, 6.0f);
    EXPECT_EQ(f->has_rgb(), i == 1);
    if (i == 1) {
      EXPECT_EQ(f->rgb, c.clouds.at("/points")[1].rgb);
    }
  }
  auto* r2 = dynamic_cast<Ros2Dataset*>(&ds);
  ASSERT_NE(r2, nullptr);
  auto tree = r2->transform_tree(ctx);
  ASSERT_TRUE(tree.ok()) << tree.error();
  auto mid = (*tree)->lookup("odom", "laser", 100.5);
  ASSERT_TRUE(mid.ok()) << mid.error();
  // odom->base_link interpolated half-way (x 1.0, yaw 0.1), then the static (0.3, 0.5).
  EXPECT_NEAR(mid->translation().x(), 1.0 + 0.3 * std::cos(0.1) - 0.5 * std::sin(0.1), 1e-9);
  EXPECT_NEAR(mid->translation().y(), 0.5 + 0.3 * std::sin(0.1) + 0.5 * std::cos(0.1), 1e-9);
  // The TF stream's product is the same tree.
  auto p = ds.read("/tf", 0, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_NE(p->get<TransformTree>(), nullptr);
  EXPECT_EQ(p->get<TransformTree>()->sample_count(), 3u);
  // The only warning: the NaN range (REP 117: invalid; +inf is a valid "no return"), once for
  // the stream although every scan has one.
  const auto warnings = ctx.warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].message.find("/scan #0: 1 of 300 ranges are NaN"), std::string::npos)
      << warnings[0].message;
}

TEST(McapWriter, RoundTripsThroughOurReaderForEveryCompression) {
  const auto content = sample_content();
  const std::string dir = test::temp_dir("mcapw");
  for (const std::string how : {"zstd", "lz4", ""}) {
    const std::string path = dir + "/out_" + (how.empty() ? "none" : how) + ".mcap";
    McapWriteOptions options;
    options.compression = how;
    options.chunk_size = 16 * 1024;  // several chunks
    ASSERT_TRUE(write_mcap(path, content, options).ok());
    auto ds = open_dataset(path);
    ASSERT_TRUE(ds.ok()) << ds.error();
    EXPECT_EQ((*ds)->format(), "mcap");
    expect_sample_content(**ds, content);
    // Ends with the footer and magic; the footer points at a summary inside the file.
    const std::string bytes = test::read_bytes(path);
    ASSERT_EQ(bytes.compare(bytes.size() - 8, 8, "\x89MCAP0\r\n", 8), 0);
    std::uint64_t summary_start = 0;
    std::memcpy(&summary_start, bytes.data() + bytes.size() - 8 - 20, 8);
    EXPECT_GT(summary_start, 0u);
    EXPECT_LT(summary_start, bytes.size());
    EXPECT_EQ(static_cast<std::uint8_t>(bytes[summary_start]), 0x03);  // the schemas first
  }
  std::filesystem::remove_all(dir);
}

TEST(McapWriter, FailedWriteLeavesTheOldFileAndNamesIt) {
  const std::string dir = test::temp_dir("mcapw_fail");
  const std::string path = test::write_bytes(dir + "/keep.mcap", "old contents");
  McapWriteOptions bad;
  bad.compression = "brotli";
  auto st = write_mcap(path, sample_content(), bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error(), path + ": unsupported MCAP chunk compression 'brotli' (zstd, lz4 or none)");
  EXPECT_EQ(test::read_bytes(path), "old contents");
  auto missing = write_mcap(dir + "/no/such/dir/x.mcap", sample_content());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find(dir + "/no/such/dir/x.mcap"), std::string::npos);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

TEST(McapWriter, EmptyContentIsAValidEmptyFile) {
  const std::string dir = test::temp_dir("mcapw_empty");
  ASSERT_TRUE(write_mcap(dir + "/e.mcap", Ros1BagContent{}).ok());
  auto ds = open_dataset(dir + "/e.mcap");
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_TRUE((*ds)->streams().empty());
  std::filesystem::remove_all(dir);
}

// A rosbag2 .db3 (the tables rosbag2's sqlite3 storage creates) holding `rows`.
struct Row {
  std::string topic, type;
  std::uint64_t stamp_ns;
  std::string cdr;
};
std::string make_db3(const std::string& path, const std::vector<Row>& rows) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT "
               "NULL, serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
               nullptr, nullptr, nullptr);
  std::map<std::string, int> ids;
  for (const auto& r : rows) {
    if (ids.count(r.topic)) continue;
    ids[r.topic] = static_cast<int>(ids.size()) + 1;
    const std::string sql = "INSERT INTO topics VALUES(" + std::to_string(ids[r.topic]) + ",'" +
                            r.topic + "','" + r.type + "','cdr','')";
    sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  }
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?,?,?)", -1, &st,
                     nullptr);
  for (const auto& r : rows) {
    sqlite3_bind_int(st, 1, ids[r.topic]);
    sqlite3_bind_int64(st, 2, static_cast<sqlite3_int64>(r.stamp_ns));
    sqlite3_bind_blob(st, 3, r.cdr.data(), static_cast<int>(r.cdr.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return path;
}

TEST(Ros2Tf, Db3TfAndTfStaticFillTheSameTreeAsRos1) {
  const auto c = sample_content();
  std::vector<Row> rows;
  for (const auto& t : c.tf) {
    auto m = ros2::encode(std::vector<StampedTransform>{t});
    rows.push_back({"/tf", m.type, m.stamp_ns, m.cdr});
  }
  auto s = ros2::encode(c.tf_static);
  rows.push_back({"/tf_static", s.type, s.stamp_ns, s.cdr});
  // A TFMessage-typed topic whose message is really a LaserScan: skipped with a warning.
  rows.push_back(
      {"/tf_other", "tf2_msgs/msg/TFMessage", 5, ros2::encode(c.scans.at("/scan")[0]).cdr});
  const std::string dir = test::temp_dir("db3tf");
  const auto path = make_db3(dir + "/tf.db3", rows);
  auto ds = open_dataset(path);
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_EQ((*ds)->format(), "rosbag2-sqlite3");
  pipeline::Context ctx;
  auto tree = dynamic_cast<Ros2Dataset&>(**ds).transform_tree(ctx);
  ASSERT_TRUE(tree.ok()) << tree.error();
  EXPECT_EQ((*tree)->sample_count(), 3u);
  auto at = (*tree)->lookup("odom", "laser", 101.0);
  ASSERT_TRUE(at.ok()) << at.error();
  EXPECT_NEAR(at->translation().x(), 2.0 + 0.3 * std::cos(0.2) - 0.5 * std::sin(0.2), 1e-9);
  // The static edge holds long after the last dynamic sample of other edges.
  EXPECT_TRUE((*tree)->lookup("base_link", "laser", 1e6).ok());
  const auto warnings = ctx.warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].message.find("skipped " + path +
                                     ": /tf_other #0: corrupt "
                                     "tf2_msgs/msg/TFMessage"),
            std::string::npos)
      << warnings[0].message;
  // Cancelling the pass is an error naming the file (a fresh dataset: the tree is cached).
  auto ds2 = open_dataset(path);
  ASSERT_TRUE(ds2.ok());
  pipeline::Context cancelled;
  cancelled.cancel();
  auto none = dynamic_cast<Ros2Dataset&>(**ds2).transform_tree(cancelled);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error(), path + ": cancelled while reading transforms");
  std::filesystem::remove_all(dir);
}

// Every message of every readable stream: a product or an error naming the file.
std::size_t read_everything(Dataset& ds) {
  pipeline::Context ctx;
  std::size_t errors = 0;
  for (const auto& s : ds.streams()) {
    for (std::size_t i = 0; i < s.count && s.readable; ++i) {
      auto p = ds.read(s.name, i, ctx);
      if (!p.ok()) {
        ++errors;
        EXPECT_NE(p.error().find(ds.path()), std::string::npos) << p.error();
      }
    }
  }
  return errors;
}

TEST(BadInput, TruncatedAndBitFlippedMcapWeWroteNeverCrash) {
  const std::string dir = test::temp_dir("mcap_bad");
  McapWriteOptions options;
  options.chunk_size = 8 * 1024;
  ASSERT_TRUE(write_mcap(dir + "/good.mcap", sample_content(), options).ok());
  const std::string bytes = test::read_bytes(dir + "/good.mcap");
  for (double frac : {0.0, 0.01, 0.5, 0.99}) {
    const auto path = test::write_bytes(
        dir + "/cut.mcap", bytes.substr(0, static_cast<std::size_t>(frac * bytes.size())));
    auto ds = open_dataset(path);
    ASSERT_FALSE(ds.ok()) << frac;
    EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
  }
  // One flipped byte inside the first chunk's compressed records: the chunk's CRC (or zstd)
  // catches it and every message of that chunk is an error naming the file.
  std::string flipped = bytes;
  flipped[bytes.size() / 8] ^= 0x10;
  const auto path = test::write_bytes(dir + "/flip.mcap", flipped);
  auto ds = open_dataset(path);
  if (ds.ok()) {
    EXPECT_GT(read_everything(**ds), 0u);
  } else {
    EXPECT_NE(ds.error().find(path), std::string::npos) << ds.error();
  }
  std::uint32_t seed = 99;
  for (int trial = 0; trial < 30; ++trial) {
    std::string f = bytes;
    for (int k = 0; k < 4; ++k) {
      seed = seed * 1664525u + 1013904223u;
      f[seed % f.size()] ^= static_cast<char>(1u << (seed >> 29));
    }
    auto d = open_dataset(test::write_bytes(dir + "/fuzz.mcap", f));
    if (d.ok()) read_everything(**d);
  }
  std::filesystem::remove_all(dir);
}

TEST(BadInput, WrongMessageTypeOnATopicIsAnErrorNamingIt) {
  // /scan declares sensor_msgs/msg/LaserScan but holds an Odometry message.
  const auto c = sample_content();
  auto odom = ros2::encode(c.odometry.at("/odom")[0]);
  auto scan = ros2::encode(c.scans.at("/scan")[0]);
  const std::string dir = test::temp_dir("db3_wrong");
  const auto path = make_db3(
      dir + "/wrong.db3", {{"/scan", scan.type, 1, odom.cdr}, {"/scan", scan.type, 2, scan.cdr}});
  auto ds = open_dataset(path);
  ASSERT_TRUE(ds.ok()) << ds.error();
  pipeline::Context ctx;
  auto bad = (*ds)->read("/scan", 0, ctx);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find(path + ": /scan #0: corrupt sensor_msgs/msg/LaserScan"),
            std::string::npos)
      << bad.error();
  auto good = (*ds)->read("/scan", 1, ctx);  // the next message still reads
  ASSERT_TRUE(good.ok()) << good.error();
  EXPECT_EQ(good->get<LaserScan>()->ranges.size(), 300u);
  std::filesystem::remove_all(dir);
}

TEST(BadInput, EmptyCloudsAndScansReadAsEmptyProducts) {
  Ros1BagContent c;
  PointCloudFrame empty;
  empty.stamp = 5.0;
  empty.frame_id = "velodyne";
  empty.cloud = std::make_shared<Cloud>();
  c.clouds["/points"] = {empty};
  LaserScan no_beams;
  no_beams.stamp = 5.0;
  no_beams.frame_id = "laser";
  c.scans["/scan"] = {no_beams};
  const std::string dir = test::temp_dir("mcap_empty_cloud");
  ASSERT_TRUE(write_mcap(dir + "/e.mcap", c).ok());
  auto ds = open_dataset(dir + "/e.mcap");
  ASSERT_TRUE(ds.ok()) << ds.error();
  pipeline::Context ctx;
  auto cloud = (*ds)->read("/points", 0, ctx);
  ASSERT_TRUE(cloud.ok()) << cloud.error();
  EXPECT_TRUE(cloud->get<PointCloudFrame>()->cloud->empty());
  auto scan = (*ds)->read("/scan", 0, ctx);
  ASSERT_TRUE(scan.ok()) << scan.error();
  EXPECT_TRUE(scan->get<LaserScan>()->ranges.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::io
