// The grid map's ratio and its normalisation (full_ratio) on hand-made cells.
#include <gtest/gtest.h>

#include "grid_map.h"

namespace agrimap::uav {
namespace {

// One 1 m cell (cell_size 1) of five points over a flat cloth at z = 0: `high` of them 1 m up.
PointCloudFrame five_points(int high) {
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 5; ++i) {
    PointXYZIRT p{};
    p.x = 0.1f + 0.1f * static_cast<float>(i), p.y = 0.5f, p.z = i < high ? 1.0f : 0.0f;
    cloud->push_back(p);
  }
  PointCloudFrame f;
  f.cloud = cloud;
  return f;
}

csf::Cloth flat_cloth() {
  csf::Cloth c;
  c.x0 = c.y0 = -1.0, c.resolution = 1.0, c.width = c.height = 3;
  c.z.assign(9, 0.0f);
  return c;
}

int only_cell(const PointCloudFrame& f, double full_ratio) {
  GridOptions o;
  o.cell_size = 1.0;
  o.full_ratio = full_ratio;
  auto g = build_grid_map(f, flat_cloth(), o);
  EXPECT_TRUE(g.ok()) << g.error();
  if (!g.ok()) return -2;
  EXPECT_EQ(g->data.size(), 1u);
  return g->data.front();
}

TEST(GridMap, FullRatioNormalisesAndCapsTheShare) {
  EXPECT_EQ(only_cell(five_points(2), 1.0), 40);   // the plain ratio: 2 of 5 points high
  EXPECT_EQ(only_cell(five_points(2), 0.5), 80);   // 0.4 / 0.5
  EXPECT_EQ(only_cell(five_points(3), 0.5), 100);  // 0.6 / 0.5, capped
  EXPECT_EQ(only_cell(five_points(0), 0.5), 0);
}

TEST(GridMap, FullRatioOutsideItsRangeIsAnError) {
  GridOptions o;
  o.full_ratio = 0.0;
  auto g = build_grid_map(five_points(1), flat_cloth(), o);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error(), "grid: full_ratio must be in (0, 1]");
}

// A 3 km square at 0.1 m (a cloud in feet taken as metres, say) is refused before allocating.
TEST(GridMap, TooManyCellsIsAnErrorNotAnAllocation) {
  auto cloud = std::make_shared<Cloud>();
  for (float v : {0.0f, 3000.0f}) {
    PointXYZIRT p{};
    p.x = p.y = v;
    cloud->push_back(p);
  }
  PointCloudFrame f;
  f.cloud = cloud;
  auto g = build_grid_map(f, flat_cloth(), GridOptions{});
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(
      g.error(),
      "grid: 9e+08 cells, more than 4e8: raise cell_size (or set unit_m for a cloud in feet)");
}

}  // namespace
}  // namespace agrimap::uav
