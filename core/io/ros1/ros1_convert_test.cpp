// PointCloud2 colour: to_ros writes PCL's packed `rgb`, from_ros reads `rgb` / `rgba`.
#include "io/ros1/ros1_convert.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace agrimap::io::ros1 {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

PointCloudFrame coloured_frame() {
  PointCloudFrame f;
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 5; ++i) {
    PointXYZIRT p{};
    p.x = static_cast<float>(i), p.y = 2.0f, p.z = -1.0f;
    cloud->push_back(p);
    // Blue 255 with red 0 sets the float's low bits only; red 255 its exponent bits.
    f.rgb.push_back({static_cast<std::uint8_t>(255 - 60 * i), static_cast<std::uint8_t>(i),
                     static_cast<std::uint8_t>(60 * i)});
  }
  f.labels = {1, 2, 3, 4, 5};
  f.cloud = cloud;
  return f;
}

TEST(Ros1Convert, ColourRoundTripsExactlyAndDropsWithItsPoint) {
  const PointCloudFrame in = coloured_frame();
  sensor_msgs::PointCloud2 msg = to_ros(in);
  ASSERT_EQ(msg.fields.back().name, "rgb");
  EXPECT_EQ(msg.fields.back().datatype, sensor_msgs::PointField::FLOAT32);
  std::size_t dropped = 0;
  auto out = from_ros(msg, &dropped);
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(dropped, 0u);
  ASSERT_TRUE(out->has_rgb());
  EXPECT_EQ(out->rgb, in.rgb);
  // A non-finite point is dropped with its colour and label.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(msg.data.data() + 1 * msg.point_step, &nan, 4);
  out = from_ros(msg, &dropped);
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(dropped, 1u);
  ASSERT_TRUE(out->has_rgb());
  EXPECT_EQ(out->rgb, (std::vector<Rgb>{in.rgb[0], in.rgb[2], in.rgb[3], in.rgb[4]}));
  EXPECT_EQ(out->labels, (std::vector<std::uint8_t>{1, 3, 4, 5}));
  // Without colour no rgb field is written.
  PointCloudFrame plain = in;
  plain.rgb.clear();
  for (const auto& f : to_ros(plain).fields) EXPECT_NE(f.name, "rgb");
}

// x y z float32 then a 4-byte colour field of the given name, type and count.
sensor_msgs::PointCloud2 xyz_colour_message(const char* name, std::uint8_t type,
                                            std::uint32_t count) {
  sensor_msgs::PointCloud2 msg;
  for (std::uint32_t k = 0; k < 4; ++k) {
    sensor_msgs::PointField f;
    f.name = k < 3 ? std::string(1, static_cast<char>('x' + k)) : name;
    f.offset = 4 * k;
    f.datatype = k < 3 ? std::uint8_t{sensor_msgs::PointField::FLOAT32} : type;
    f.count = k < 3 ? 1 : count;
    msg.fields.push_back(f);
  }
  msg.height = 1;
  msg.width = 2;
  msg.point_step = 16;
  msg.row_step = 32;
  msg.data.assign(32, 0);
  return msg;
}

TEST(Ros1Convert, PackedFloatRgbAndUintRgbaGiveTheirColours) {
  // As pcl::PointXYZRGB publishes it: 0xAARRGGBB bits in a float32 named rgb, alpha 255.
  auto msg = xyz_colour_message("rgb", sensor_msgs::PointField::FLOAT32, 1);
  const std::uint32_t packed[2] = {0xFF102030u, 0x00FF00C8u};
  for (int i = 0; i < 2; ++i) std::memcpy(msg.data.data() + 16 * i + 12, &packed[i], 4);
  auto out = from_ros(msg, nullptr);
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(out->rgb, (std::vector<Rgb>{{0x10, 0x20, 0x30}, {0xFF, 0x00, 0xC8}}));
  msg.fields[3].name = "rgba";
  msg.fields[3].datatype = sensor_msgs::PointField::UINT32;
  out = from_ros(msg, nullptr);
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(out->rgb, (std::vector<Rgb>{{0x10, 0x20, 0x30}, {0xFF, 0x00, 0xC8}}));
}

TEST(Ros1Convert, ColourFieldInAnotherLayoutIsAnErrorNamingIt) {
  auto out = from_ros(xyz_colour_message("rgb", sensor_msgs::PointField::UINT8, 3), nullptr);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error(),
            "PointCloud2 field 'rgb' (datatype 2, count 3) is not one packed 0x00RRGGBB colour "
            "(FLOAT32, UINT32 or INT32, count 1)");
  out = from_ros(xyz_colour_message("rgba", sensor_msgs::PointField::UINT16, 2), nullptr);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().find("'rgba' (datatype 4, count 2)"), std::string::npos) << out.error();
}

}  // namespace
}  // namespace agrimap::io::ros1
