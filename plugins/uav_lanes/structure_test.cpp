// The structure map of a synthetic row raster finds the rows and their direction.
#include "structure.h"

#include <gtest/gtest.h>

#include "test_scene.h"

namespace agrimap::uav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Share of the known cells where the structure map and the true rows (gap-free) agree.
double agreement(const OccupancyGrid& map, const testing::Rows& r) {
  double same = 0, n = 0;
  for (int cy = 0; cy < map.height(); ++cy) {
    for (int cx = 0; cx < map.width(); ++cx) {
      if (map.at(cx, cy) < 0) continue;
      const Eigen::Vector2d l = testing::world_to_layout(r, map.geometry.cell_centre(cx, cy));
      same += (map.at(cx, cy) == 100) == testing::on_row(r, l.x(), l.y());
      ++n;
    }
  }
  return same / n;
}

TEST(Structure, FindsTheRowsAndTheirDirection) {
  testing::Rows r;
  r.count = 6;
  r.angle = 0.3;  // rows along 90 + 17.2 deg from +x
  const OccupancyGrid grid = testing::row_raster(r, 0.1, 0.15);
  auto s = compute_structure(grid, StructureOptions{});
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_NEAR(s->direction, kPi / 2 + 0.3, 0.2 * kPi / 180);
  ASSERT_EQ(s->rows.size(), 6u);
  for (std::size_t i = 0; i + 1 < s->rows.size(); ++i) {
    const double c0 = 0.5 * (s->rows[i].x_min + s->rows[i].x_max);
    const double c1 = 0.5 * (s->rows[i + 1].x_min + s->rows[i + 1].x_max);
    EXPECT_NEAR(c1 - c0, 2.0, 0.15) << "row " << i;
    // The 2.5 m of smoothing along the rows shortens the outer rows by up to 0.6 m an end.
    EXPECT_NEAR(s->rows[i].y_max - s->rows[i].y_min, 20.0, 1.5) << "row " << i;
  }
  EXPECT_EQ(s->kernels, 36);
  // The 15 % missing plants are closed; what differs is the rows' rounded ends and widths.
  EXPECT_GT(agreement(s->map, r), 0.93);
  EXPECT_LT(agreement(grid, r), 0.99);  // the gaps are in the input
}

TEST(Structure, KernelsCrossedOrPaired) {
  StructureOptions o;
  EXPECT_EQ(kernel_widths(o).size(), 36u);
  o.combination = KernelCombination::kPaired;
  const auto paired = kernel_widths(o);
  ASSERT_EQ(paired.size(), 6u);
  EXPECT_NEAR(paired[5].first, 0.7, 1e-9);
  EXPECT_NEAR(paired[5].second, 1.5, 1e-9);
}

TEST(Structure, AFlatMapHasNoRows) {
  GridGeometry g;
  g.width = g.height = 100;
  g.resolution = 0.1;
  auto s = compute_structure(OccupancyGrid::make(g, 0), StructureOptions{});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(), "no rows found: the grid map has no dominant line direction");
  EXPECT_FALSE(compute_structure(OccupancyGrid{}, StructureOptions{}).ok());
}

}  // namespace
}  // namespace agrimap::uav
