#include "render/cloud_colors.h"

#include <gtest/gtest.h>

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
  const auto rgb = cloud_colors(cloud, order, ColorMode::kClass, {}, nullptr, &classes);
  EXPECT_EQ(at(rgb, 1), (std::array<std::uint8_t, 3>{170, 110, 40}));  // point 0: ground
  EXPECT_EQ(at(rgb, 2), (std::array<std::uint8_t, 3>{20, 110, 30}));   // point 1: high veg
  const Rgb8 other = category_colour(200);
  EXPECT_EQ(at(rgb, 0), (std::array<std::uint8_t, 3>{other.r, other.g, other.b}));
  // Without classes kClass is drawn by height, as kRgb is without colours.
  EXPECT_EQ(cloud_colors(cloud, order, ColorMode::kClass, {}),
            cloud_colors(cloud, order, ColorMode::kHeight, {}));
}

}  // namespace
}  // namespace agrimap::render
