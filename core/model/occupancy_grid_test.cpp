#include "model/occupancy_grid.h"

#include <gtest/gtest.h>

namespace agrimap {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GridGeometry, WorldCellConversionsWithOffset) {
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  g.resolution = 0.5;
  g.origin = {1.0, 2.0, 0.0};
  EXPECT_TRUE(g.cell_centre(0, 0).isApprox(Eigen::Vector2d(1.25, 2.25)));
  EXPECT_EQ(g.world_to_cell({1.26, 2.9}), Eigen::Vector2i(0, 1));
  EXPECT_EQ(g.world_to_cell({0.99, 2.0}), Eigen::Vector2i(-1, 0));  // just outside
  EXPECT_EQ(g.index(3, 2), 11u);
  EXPECT_EQ(g.cell_count(), 12u);
}

TEST(GridGeometry, RotatedOrigin) {
  GridGeometry g;
  g.width = 4;
  g.height = 4;
  g.resolution = 0.5;
  g.origin = {0.0, 0.0, kPi / 2};  // grid +x points along map +y
  const Eigen::Vector2d c = g.cell_centre(1, 0);
  EXPECT_TRUE(c.isApprox(Eigen::Vector2d(-0.25, 0.75))) << c.transpose();
  EXPECT_EQ(g.world_to_cell(c), Eigen::Vector2i(1, 0));
}

TEST(OccupancyGrid, ValuesValidityAndBytes) {
  GridGeometry g;
  g.width = 3;
  g.height = 2;
  g.resolution = 0.1;
  OccupancyGrid grid = OccupancyGrid::make(g);
  EXPECT_TRUE(grid.valid());
  EXPECT_EQ(grid.at(2, 1), OccupancyGrid::kUnknown);
  grid.at(2, 1) = 100;
  EXPECT_EQ(grid.value_at({0.25, 0.15}), 100);
  EXPECT_EQ(grid.value_at({-0.01, 0.15}), OccupancyGrid::kUnknown);
  EXPECT_EQ(grid.value_at({1e300, -1e300}), OccupancyGrid::kUnknown);  // no int overflow
  grid.data[0] = 101;
  EXPECT_FALSE(grid.valid());
  grid.data.pop_back();
  EXPECT_FALSE(grid.valid());
  grid.geo = GeoReference{"", 32632};
  EXPECT_GE(product_bytes(grid), sizeof(OccupancyGrid) + 5);
}

}  // namespace
}  // namespace agrimap
