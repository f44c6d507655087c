#include "eval/crop_row.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::eval {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

// 10 x 5 m free grid at 0.1 m with an occupied row over cells cx 10..49, cy 20..23
// (x 1.0-5.0 m, y 2.0-2.4 m) and an empty gap over cx 20..22 (x 2.0-2.3 m).
OccupancyGrid row_grid() {
  GridGeometry g;
  g.width = 100;
  g.height = 50;
  g.resolution = 0.1;
  OccupancyGrid grid = OccupancyGrid::make(g, 0);
  for (int cy = 20; cy <= 23; ++cy) {
    for (int cx = 10; cx <= 49; ++cx) grid.at(cx, cy) = (cx >= 20 && cx <= 22) ? 0 : 100;
  }
  return grid;
}

// Cell centres x 0.95 .. 5.05 (cx 9..50) and y 2.05 .. 2.35 (cy 20..23).
Polygon row_polygon() { return {{0.92, 1.98}, {5.08, 1.98}, {5.08, 2.42}, {0.92, 2.42}}; }

TEST(CropRow, HandComputedRowWithGap) {
  const auto m = compute_crop_row_metrics(row_grid(), row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->polygon_cells, 42u * 4u);
  EXPECT_EQ(m->occupied_cells, 37u * 4u);
  EXPECT_NEAR(m->row_length, 4.0, 1e-9);  // cx 10..49
  EXPECT_NEAR(m->max_gap, 0.3, 1e-9);     // cx 20..22
  EXPECT_NEAR(m->polygon_length, 4.2, 1e-9);
  EXPECT_NEAR(std::abs(m->axis.x()), 1.0, 1e-12);
}

TEST(CropRow, OneOccupiedCellClosesTheCrossSection) {
  OccupancyGrid grid = row_grid();
  grid.at(21, 22) = 100;  // the gap is now 20 and 22, one cell each
  const auto m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_NEAR(m->max_gap, 0.1, 1e-9);
  EXPECT_EQ(m->occupied_cells, 37u * 4u + 1u);
}

TEST(CropRow, ThresholdIsInclusive) {
  OccupancyGrid grid = row_grid();
  for (auto& v : grid.data) v = v == 100 ? 64 : v;
  auto m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->occupied_cells, 0u);
  EXPECT_EQ(m->row_length, 0.0);
  EXPECT_FALSE(m->warnings.empty());
  CropRowOptions o;
  o.occupied_threshold = 64;
  EXPECT_EQ(compute_crop_row_metrics(grid, row_polygon(), o)->occupied_cells, 37u * 4u);
}

// The length runs edge to edge over the occupied bins: n occupied bins in a row are n bins
// long, not n - 1 (centre to centre) and not the number of occupied bins (which skips gaps).
TEST(CropRow, OneOccupiedCellIsOneBinLong) {
  GridGeometry g;
  g.width = 100;
  g.height = 50;
  g.resolution = 0.1;
  OccupancyGrid grid = OccupancyGrid::make(g, 0);
  grid.at(30, 21) = 100;
  const auto m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->occupied_cells, 1u);
  EXPECT_NEAR(m->row_length, 0.1, 1e-9);
  EXPECT_NEAR(m->max_gap, 0.0, 1e-9);
}

// One occupied cell beyond the row's end, inside the polygon (what a support rod standing out
// of the canopy leaves in the map), lengthens the row by exactly its bin.
TEST(CropRow, ALoneCellBeyondTheRowEndAddsItsBin) {
  OccupancyGrid grid = row_grid();
  grid.at(9, 21) = 100;  // before cx 10, centre x 0.95 (inside the polygon)
  auto m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->occupied_cells, 37u * 4u + 1u);
  EXPECT_NEAR(m->row_length, 4.1, 1e-9);  // cx 9..49
  grid.at(50, 23) = 100;                  // and after cx 49
  m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_NEAR(m->row_length, 4.2, 1e-9);  // cx 9..50
  EXPECT_NEAR(m->max_gap, 0.3, 1e-9);
}

// Cells whose centre lies outside the polygon (the next row, a wall) count for nothing, even
// when the polygon's edge crosses them.
TEST(CropRow, OccupiedCellsWithTheirCentreOutsideDoNotCount) {
  OccupancyGrid grid = row_grid();
  grid.at(8, 21) = 100;   // centre x 0.85 < 0.92
  grid.at(51, 21) = 100;  // centre x 5.15 > 5.08
  grid.at(30, 24) = 100;  // centre y 2.45 > 2.42
  grid.at(21, 19) = 100;  // centre y 1.95 < 1.98, in the gap's columns
  const auto m = compute_crop_row_metrics(grid, row_polygon());
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->polygon_cells, 42u * 4u);
  EXPECT_EQ(m->occupied_cells, 37u * 4u);
  EXPECT_NEAR(m->row_length, 4.0, 1e-9);
  EXPECT_NEAR(m->max_gap, 0.3, 1e-9);
}

TEST(CropRow, RotatedGridGivesTheSameAnswer) {
  // The same grid turned 30 deg about a shifted origin; the polygon turned with it.
  OccupancyGrid grid = row_grid();
  const double yaw = 30.0 * 3.14159265358979323846 / 180.0;
  grid.geometry.origin = {4.0, -1.0, yaw};
  const Eigen::Rotation2Dd R(yaw);
  Polygon poly;
  for (const auto& v : row_polygon()) poly.push_back(Eigen::Vector2d(4.0, -1.0) + R * v);
  const auto m = compute_crop_row_metrics(grid, poly);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->occupied_cells, 37u * 4u);
  EXPECT_NEAR(m->row_length, 4.0, 1e-9);
  EXPECT_NEAR(m->max_gap, 0.3, 1e-9);
  EXPECT_NEAR(m->axis.x(), std::cos(yaw), 1e-9);
  EXPECT_NEAR(m->axis.y(), std::sin(yaw), 1e-9);
}

TEST(CropRow, GivenAxisAndBinWidth) {
  CropRowOptions o;
  o.axis = Eigen::Vector2d(-2.0, 0.0);  // normalised and flipped to +x
  o.bin_width = 0.2;
  const auto m = compute_crop_row_metrics(row_grid(), row_polygon(), o);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_NEAR(m->axis.x(), 1.0, 1e-12);
  // Bins of two cells (cx 9-10, 11-12, ...): the gap cx 20..22 empties only bin 21-22.
  EXPECT_NEAR(m->max_gap, 0.2, 1e-9);
  EXPECT_NEAR(m->row_length, 4.2, 1e-9);  // bins 9-10 .. 49-50
}

TEST(CropRow, Errors) {
  EXPECT_FALSE(compute_crop_row_metrics(row_grid(), {{0, 0}, {1, 1}}).ok());
  EXPECT_FALSE(compute_crop_row_metrics(row_grid(), {{50, 50}, {51, 50}, {51, 51}, {50, 51}}).ok());
  OccupancyGrid bad = row_grid();
  bad.data.pop_back();
  EXPECT_FALSE(compute_crop_row_metrics(bad, row_polygon()).ok());
}

TEST(PointInPolygon, ConcavePolygon) {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, l));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, l));
}

}  // namespace
}  // namespace agrimap::eval
