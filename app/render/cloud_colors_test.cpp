#include "render/cloud_colors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::render {
namespace {

std::array<std::uint8_t, 3> at(const std::vector<std::uint8_t>& rgb, std::size_t k) {
  return {rgb[3 * k], rgb[3 * k + 1], rgb[3 * k + 2]};
}

TEST(CloudColors, ClassModeDrawsAsprsColoursAndFallsBackWithoutClasses) {
  Cloud cloud;
  for (int i = 0; i < 3; ++i) {
    PointXYZIRT p{};
    p.z = static_cast<float>(i);
    cloud.push_back(p);
  }
  const PointColours classes = class_colours({2, 5, 200});  // ground, high vegetation, other
  const std::vector<std::uint32_t> order{2, 0, 1};
  const auto rgb = cloud_colors(cloud, order, ColorMode::kClass, {}, {nullptr, &classes});
  EXPECT_EQ(at(rgb, 1), (std::array<std::uint8_t, 3>{170, 110, 40}));  // point 0: ground
  EXPECT_EQ(at(rgb, 2), (std::array<std::uint8_t, 3>{20, 110, 30}));   // point 1: high veg
  const Rgb8 other = category_colour(200);
  EXPECT_EQ(at(rgb, 0), (std::array<std::uint8_t, 3>{other.r, other.g, other.b}));
  // Without classes kClass is drawn by height, as kRgb is without colours.
  EXPECT_EQ(cloud_colors(cloud, order, ColorMode::kClass, {}),
            cloud_colors(cloud, order, ColorMode::kHeight, {}));
}

Cloud flat_cloud(std::size_t n) {
  Cloud cloud;
  for (std::size_t i = 0; i < n; ++i) cloud.push_back(PointXYZIRT{});
  return cloud;
}

std::array<std::uint8_t, 3> ramp_at(float t) {
  const Rgb8 c = ramp_colour(ColorMode::kField, t);
  return {c.r, c.g, c.b};
}

TEST(CloudColors, FieldModeRampsOverTheValuesNotTheHeight) {
  const Cloud cloud = flat_cloud(101);  // all at z 0: a height ramp would be one colour
  ScalarField f{"gps_time", "s", false, std::vector<float>(101), 3.5e8};
  for (std::size_t i = 0; i < 101; ++i) f.values[i] = static_cast<float>(i);
  const std::vector<std::uint32_t> order{0, 50, 100};
  const auto rgb = cloud_colors(cloud, order, ColorMode::kField, {}, {nullptr, nullptr, &f});
  const ResolvedMode r = resolve_mode(cloud, ColorMode::kField, {nullptr, nullptr, &f});
  EXPECT_EQ(r.mode, ColorMode::kField);
  EXPECT_FLOAT_EQ(r.range.lo, 2.f);  // the 2nd..98th percentile
  EXPECT_FLOAT_EQ(r.range.hi, 98.f);
  EXPECT_EQ(at(rgb, 0), ramp_at(0.f));
  EXPECT_EQ(at(rgb, 1), ramp_at(0.5f));
  EXPECT_EQ(at(rgb, 2), ramp_at(1.f));
  EXPECT_NE(at(rgb, 0), at(rgb, 2));
  // A constant field the user chose stays a field (one colour), and NaN is "no data" grey.
  const Cloud three = flat_cloud(3);
  f.values = {4.f, 4.f, std::nanf("")};
  const auto flat = cloud_colors(three, {0, 1, 2}, ColorMode::kField, {}, {nullptr, nullptr, &f});
  EXPECT_EQ(at(flat, 0), at(flat, 1));
  EXPECT_EQ(at(flat, 2), (std::array<std::uint8_t, 3>{90, 90, 90}));
  // A field that does not match the cloud falls back to height, like kRgb without colours.
  f.values = {1.f};
  EXPECT_EQ(resolve_mode(three, ColorMode::kField, {nullptr, nullptr, &f}).mode,
            ColorMode::kHeight);
}

TEST(CloudColors, CategoricalFieldOneColourPerValue) {
  const Cloud cloud = flat_cloud(4);
  const ScalarField f{"point_source_id", "", true, {7.f, 8.f, 7.f, 17.f}, 0.0};
  const auto rgb = cloud_colors(cloud, {0, 1, 2, 3}, ColorMode::kField, {}, {nullptr, nullptr, &f});
  EXPECT_EQ(at(rgb, 0), at(rgb, 2));
  EXPECT_NE(at(rgb, 0), at(rgb, 1));
  const Rgb8 c = field_category_colour(8.f);
  EXPECT_EQ(at(rgb, 1), (std::array<std::uint8_t, 3>{c.r, c.g, c.b}));
  EXPECT_TRUE(resolve_mode(cloud, ColorMode::kField, {nullptr, nullptr, &f}).range.hi ==
              resolve_mode(cloud, ColorMode::kField, {nullptr, nullptr, &f}).range.lo)
      << "a categorical field has no ramp";
}

}  // namespace
}  // namespace agrimap::render
