#include "io/ros2/cdr_reader.h"

#include <gtest/gtest.h>

#include <cstring>

#include "io/ros2/ros2_messages.h"
#include "model/cloud.h"
#include "model/laser_scan.h"
#include "model/odometry.h"

namespace agrimap::io {
namespace {

// A CDR writer for the tests: XCDR1 with alignment counted after the 4-byte header.
struct CdrWriter {
  explicit CdrWriter(bool big) : big_(big) {
    bytes = {0, static_cast<std::uint8_t>(big ? 0 : 1), 0, 0};
  }
  template <class T>
  CdrWriter& put(T v) {
    while ((bytes.size() - 4) % sizeof(T)) bytes.push_back(0);
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    bytes.insert(bytes.end(), b, b + sizeof(T));
    return *this;
  }
  CdrWriter& str(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size() + 1));
    bytes.insert(bytes.end(), s.begin(), s.end());
    bytes.push_back(0);
    return *this;
  }
  CdrWriter& header(std::int32_t sec, std::uint32_t nsec, const std::string& frame) {
    return put(sec).put(nsec).str(frame);
  }
  std::vector<std::uint8_t> bytes;
  bool big_;
};

TEST(Cdr, AlignmentAndBothByteOrders) {
  for (bool big : {false, true}) {
    CdrWriter w(big);
    w.put(std::uint8_t{7}).put(double{1.25}).put(std::uint16_t{513}).str("ab").put(float{-2.5f});
    CdrReader r(w.bytes.data(), w.bytes.size());
    EXPECT_EQ(r.big_endian(), big);
    std::uint8_t u8 = 0;
    double d = 0;
    std::uint16_t u16 = 0;
    std::string s;
    float f = 0;
    EXPECT_TRUE(r.read(&u8) && r.read(&d) && r.read(&u16) && r.read(&s) && r.read(&f));
    EXPECT_EQ(u8, 7);
    EXPECT_EQ(d, 1.25);  // at offset 8 after the header: 7 bytes of padding
    EXPECT_EQ(u16, 513);
    EXPECT_EQ(s, "ab");
    EXPECT_EQ(f, -2.5f);
    EXPECT_EQ(r.remaining(), 0u);
    EXPECT_FALSE(r.read(&u8));
    EXPECT_FALSE(r.ok());
  }
}

TEST(Cdr, BadHeadersAndHugeLengthsFailCleanly) {
  const std::uint8_t pl_cdr[] = {0, 3, 0, 0, 1, 2, 3, 4};
  EXPECT_FALSE(CdrReader(pl_cdr, sizeof(pl_cdr)).ok());
  EXPECT_FALSE(CdrReader(pl_cdr, 2).ok());
  CdrWriter w(false);
  w.put(std::uint32_t{0xfffffff0u});  // a sequence length far beyond the message
  CdrReader r(w.bytes.data(), w.bytes.size());
  std::vector<float> v;
  EXPECT_FALSE(r.read(&v));
  EXPECT_NE(r.error().find("past the message end"), std::string::npos) << r.error();
}

TEST(Cdr, LaserScanTruncatedAnywhereIsAnError) {
  CdrWriter w(false);
  w.header(10, 500000000u, "laser");
  for (float f : {-1.0f, 1.0f, 0.5f, 0.0f, 0.1f, 0.02f, 5.6f}) w.put(f);
  w.put(std::uint32_t{3}).put(1.0f).put(2.0f).put(3.0f).put(std::uint32_t{0});
  pipeline::Context ctx;
  auto p = ros2::decode("sensor_msgs/msg/LaserScan", w.bytes.data(), w.bytes.size(), 1, "t", ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  const auto* s = p->get<LaserScan>();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->frame_id, "laser");
  EXPECT_DOUBLE_EQ(s->stamp, 10.5);
  EXPECT_EQ(s->ranges, (std::vector<float>{1, 2, 3}));
  EXPECT_FLOAT_EQ(s->range_max, 5.6f);
  for (std::size_t n = 0; n < w.bytes.size(); ++n) {
    EXPECT_FALSE(ros2::decode("sensor_msgs/msg/LaserScan", w.bytes.data(), n, 1, "t", ctx).ok());
  }
}

TEST(Cdr, OdometryBigEndian) {
  CdrWriter w(true);
  w.header(3, 0, "odom").str("base_link");
  for (double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}) w.put(v);  // position, quaternion
  for (int i = 0; i < 36; ++i) w.put(double{0.0});
  for (double v : {0.5, 0.0, 0.0, 0.0, 0.0, 0.25}) w.put(v);  // linear, angular twist
  for (int i = 0; i < 36; ++i) w.put(i == 35 ? 9.0 : 0.0);
  pipeline::Context ctx;
  auto p = ros2::decode("nav_msgs/msg/Odometry", w.bytes.data(), w.bytes.size(), 1, "t", ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  const auto* o = p->get<Odometry>();
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->frame_id, "odom");
  EXPECT_EQ(o->child_frame_id, "base_link");
  EXPECT_EQ(o->position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(o->linear_velocity.x(), 0.5);
  EXPECT_EQ(o->angular_velocity.z(), 0.25);
  EXPECT_EQ(o->twist_covariance[35], 9.0);
}

TEST(Cdr, PointCloud2WithIntensity) {
  CdrWriter w(false);
  w.header(1, 0, "velodyne").put(std::uint32_t{1}).put(std::uint32_t{2});
  w.put(std::uint32_t{4});
  const char* names[4] = {"x", "y", "z", "intensity"};
  for (std::uint32_t i = 0; i < 4; ++i) {
    w.str(names[i]).put(i * 4).put(std::uint8_t{7}).put(std::uint32_t{1});  // FLOAT32
  }
  w.put(std::uint8_t{0}).put(std::uint32_t{16}).put(std::uint32_t{32});
  const float pts[8] = {1, 2, 3, 10, 4, 5, 6, 20};
  w.put(std::uint32_t{32});
  const auto* b = reinterpret_cast<const std::uint8_t*>(pts);
  w.bytes.insert(w.bytes.end(), b, b + sizeof(pts));
  w.put(std::uint8_t{1});
  pipeline::Context ctx;
  auto p = ros2::decode("sensor_msgs/msg/PointCloud2", w.bytes.data(), w.bytes.size(), 1, "t", ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  const auto* f = p->get<PointCloudFrame>();
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->cloud->size(), 2u);
  EXPECT_EQ(f->frame_id, "velodyne");
  EXPECT_FLOAT_EQ(f->cloud->points[1].x, 4.0f);
  EXPECT_FLOAT_EQ(f->cloud->points[1].intensity, 20.0f);
  EXPECT_TRUE(f->has_field("intensity"));
}

}  // namespace
}  // namespace agrimap::io
