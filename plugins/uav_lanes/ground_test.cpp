// The ground step on clouds in other units: a cloud in feet without a CRS (unit_m) gives the
// classes of the same cloud in metres; unit_m on a cloud whose CRS names its unit is refused.
// A tiled run equals an untiled one on agrisim's berry scene within a stated tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "ground.h"
#include "test_scene.h"
#include "uav.h"

namespace agrimap::uav {
namespace {

constexpr double kFoot = 0.3048;  // [m]

testing::Rows orchard() {
  testing::Rows r;
  r.count = 4;
  r.length = 12.0;
  r.density = 200.0;
  return r;
}

// The same points with coordinates in feet.
PointCloudFrame in_feet(const PointCloudFrame& metres) {
  PointCloudFrame f = metres;
  auto c = std::make_shared<Cloud>(*metres.cloud);
  for (auto& p : c->points) {
    p.x = static_cast<float>(p.x / kFoot), p.y = static_cast<float>(p.y / kFoot);
    p.z = static_cast<float>(p.z / kFoot);
  }
  f.cloud = c;
  return f;
}

TEST(Ground, FeetWithUnitMGiveTheClassesOfMetres) {
  const PointCloudFrame metres = testing::row_cloud(orchard());
  pipeline::Context ctx;
  GroundOptions o;
  auto ref = filter_ground(metres, o, ctx);
  ASSERT_TRUE(ref.ok()) << ref.error();
  o.unit_m = kFoot;
  auto feet = filter_ground(in_feet(metres), o, ctx);
  ASSERT_TRUE(feet.ok()) << feet.error();
  ASSERT_EQ(feet->cloud.cloud->size(), ref->cloud.cloud->size());
  // Rounding through feet moves a point by < 1 um; classes may differ only on the boundary.
  EXPECT_NEAR(static_cast<double>(feet->ground), static_cast<double>(ref->ground),
              0.001 * static_cast<double>(ref->ground));
  EXPECT_GT(ref->ground, metres.cloud->size() / 2);
  EXPECT_DOUBLE_EQ(feet->cloud.georef.metres_per_unit.x(), kFoot);
  const auto& p = feet->cloud.cloud->points.back();
  const auto& q = ref->cloud.cloud->points.back();
  EXPECT_NEAR(p.x, q.x, 1e-4);
  EXPECT_NEAR(p.z, q.z, 1e-4);
  EXPECT_EQ(feet->cloth.resolution, 0.5);  // metres, as the parameter says
  // Without unit_m the 0.5 "m" cloth is 0.5 ft: 3.3 x more particles per axis.
  o.unit_m = 1.0;
  auto as_is = filter_ground(in_feet(metres), o, ctx);
  ASSERT_TRUE(as_is.ok()) << as_is.error();
  EXPECT_GT(as_is->cloth.width, 3 * ref->cloth.width);
}

TEST(Ground, UnitMOnACloudWithAKnownUnitIsAnError) {
  PointCloudFrame f = testing::row_cloud(orchard());
  f.georef.metres_per_unit = Eigen::Vector3d::Constant(kFoot);
  f.georef.unit = "US survey foot";
  pipeline::Context ctx;
  GroundOptions o;
  o.unit_m = kFoot;
  auto r = filter_ground(f, o, ctx);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(),
            "ground: the cloud's CRS gives its unit (US survey foot), already converted to "
            "metres: leave unit_m at 1");
}

// Tiles of 150 k points (12 tiles on agrisim's 0.1 ha berry scene, 1.05 M points) grown by
// 3 m, against one cloth: the classes of at least 99.5 % of the points equal (measured
// 99.96 %), the cloth under 99 % of the ground points within 5 cm.
TEST(Ground, TiledEqualsUntiledOnTheBerryScene) {
  agrisim::UavConfig cfg;
  cfg.area_ha = 0.1;
  pipeline::Context ctx;
  auto scene = agrisim::simulate_uav(cfg, ctx);
  ASSERT_TRUE(scene.ok()) << scene.error();
  const PointCloudFrame& f = scene->cloud.frame;
  GroundOptions o;
  o.max_height = 100.0;  // keep every point, so that both results line up
  auto one = filter_ground(f, o, ctx);
  ASSERT_TRUE(one.ok()) << one.error();
  EXPECT_EQ(one->tiles, 1);
  o.tiles.tile_points = 150'000;
  o.tiles.overlap = 3.0;
  auto tiled = filter_ground(f, o, ctx);
  ASSERT_TRUE(tiled.ok()) << tiled.error();
  EXPECT_GE(tiled->tiles, 6);
  ASSERT_EQ(tiled->cloud.labels.size(), one->cloud.labels.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < one->cloud.labels.size(); ++i)
    differ += one->cloud.labels[i] != tiled->cloud.labels[i];
  const double n = static_cast<double>(one->cloud.labels.size());
  std::printf("%d tiles: %zu of %.0f classes differ\n", tiled->tiles, differ, n);
  EXPECT_LT(static_cast<double>(differ), 0.005 * n);
  const csf::Cloth &a = one->cloth, &b = tiled->cloth;
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  // The terrain (the cloth under the ground points) within 5 cm; where the cloth hangs over
  // crops its height depends on when each tile settled (up to 0.3 m apart, no class changes).
  std::size_t ground = 0, off = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < one->cloud.labels.size(); ++i) {
    if (one->cloud.labels[i] != kClassGround) continue;
    const auto& p = one->cloud.cloud->points[i];
    const double d = std::abs(a.height_at(p.x, p.y) - b.height_at(p.x, p.y));
    ++ground, off += !(d <= 0.05), worst = std::max(worst, d);
  }
  std::printf("cloth at %zu ground points: %zu more than 5 cm apart, worst %.3f m\n", ground, off,
              worst);
  EXPECT_LT(static_cast<double>(off), 0.01 * static_cast<double>(ground));
}

}  // namespace
}  // namespace agrimap::uav
