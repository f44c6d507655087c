#include "edit/grid_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace agrimap::edit {
namespace {

using Eigen::Vector2d;

// A w x h grid of 0.1 m cells at the origin, every cell `fill`.
OccupancyGrid grid(int w, int h, std::int8_t fill = 0, Pose2 origin = {}) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.1;
  g.origin = origin;
  return OccupancyGrid::make(g, fill);
}

std::set<std::pair<int, int>> cells_with(const OccupancyGrid& g, std::int8_t v) {
  std::set<std::pair<int, int>> out;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.at(x, y) == v) out.insert({x, y});
    }
  }
  return out;
}

StrokeEdit stroke(std::vector<Vector2d> pts, double radius, CellValue v = CellValue::kOccupied) {
  return StrokeEdit{std::move(pts), radius, v};
}

TEST(Stroke, ADabPaintsTheCellUnderIt) {
  OccupancyGrid g = grid(10, 10);
  const ApplyResult r = apply_edit(stroke({{0.25, 0.35}}, 0.0), g);
  EXPECT_EQ(r.covered, 1u);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].index, 32u);
  EXPECT_EQ(r.changes[0].before, 0);
  EXPECT_EQ(r.changes[0].after, 100);
  EXPECT_EQ(cells_with(g, 100), (std::set<std::pair<int, int>>{{2, 3}}));
}

TEST(Stroke, RadiusTakesTheCellsWhoseCentresAreWithinIt) {
  OccupancyGrid g = grid(10, 10);
  // Along row 5; the centres of rows 4 and 6 are exactly 0.1 m away and count.
  const ApplyResult r = apply_edit(stroke({{0.05, 0.55}, {0.95, 0.55}}, 0.1), g);
  EXPECT_EQ(r.covered, 30u);
  std::set<std::pair<int, int>> want;
  for (int x = 0; x < 10; ++x) want.insert({{x, 4}, {x, 5}, {x, 6}});
  EXPECT_EQ(cells_with(g, 100), want);
  // A second pass over the same cells changes nothing.
  EXPECT_TRUE(apply_edit(stroke({{0.05, 0.55}, {0.95, 0.55}}, 0.1), g).changes.empty());
}

TEST(Stroke, DabWithRadiusIsADisc) {
  OccupancyGrid g = grid(10, 10);
  (void)apply_edit(stroke({{0.5, 0.5}}, 0.1), g);  // on the corner of cells 4 and 5
  // Centres within 0.1 m of (0.5, 0.5): the four cells around the corner (0.0707 m).
  EXPECT_EQ(cells_with(g, 100), (std::set<std::pair<int, int>>{{4, 4}, {5, 4}, {4, 5}, {5, 5}}));
}

TEST(Stroke, ThinLinesVisitEveryCellTheyCross) {
  // Against dense sampling of the segment, on random segments (which almost surely miss
  // cell corners, where "crossing" is ambiguous).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 1.3);
  for (int trial = 0; trial < 200; ++trial) {
    OccupancyGrid g = grid(10, 10);
    const Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    (void)apply_edit(LineEdit{a, b, 0.0, CellValue::kOccupied}, g);
    std::set<std::pair<int, int>> want;
    for (int k = 0; k <= 200000; ++k) {
      const Vector2d p = a + (b - a) * (k / 200000.0);
      const int cx = static_cast<int>(std::floor(p.x() / 0.1));
      const int cy = static_cast<int>(std::floor(p.y() / 0.1));
      if (cx >= 0 && cy >= 0 && cx < 10 && cy < 10) want.insert({cx, cy});
    }
    ASSERT_EQ(cells_with(g, 100), want)
        << "segment (" << a.transpose() << ") - (" << b.transpose() << ")";
  }
}

TEST(Stroke, FollowsARotatedGridOrigin) {
  // Grid x along map +y, corner at map (1, 0): map (0.95, 0.25) is in cell (2, 0).
  OccupancyGrid g = grid(10, 10, 0, Pose2{1.0, 0.0, M_PI / 2});
  (void)apply_edit(stroke({{0.95, 0.25}}, 0.0, CellValue::kUnknown), g);
  EXPECT_EQ(cells_with(g, -1), (std::set<std::pair<int, int>>{{2, 0}}));
}

TEST(Stroke, OutsideTheGridCoversNothing) {
  OccupancyGrid g = grid(10, 10);
  const ApplyResult r = apply_edit(stroke({{5.0, 5.0}, {6.0, 5.0}}, 0.2), g);
  EXPECT_EQ(r.covered, 0u);
  EXPECT_TRUE(r.changes.empty());
}

TEST(Stroke, RevertRestoresEveryCell) {
  OccupancyGrid g = grid(10, 10, OccupancyGrid::kUnknown);
  g.at(3, 3) = 40;
  const OccupancyGrid before = g;
  const ApplyResult r = apply_edit(stroke({{0.0, 0.0}, {1.0, 0.7}, {0.2, 0.9}}, 0.15), g);
  EXPECT_GT(r.changes.size(), 20u);
  EXPECT_NE(g.data, before.data);
  revert_changes(r.changes, g);
  EXPECT_EQ(g.data, before.data);
}

// Row 2 of a 20 x 5 grid: occupied 2-3, gap 4-6 (0.3 m), occupied 7, gap 8-12 (0.5 m),
// occupied 13, then 14-19 empty to the edge. Everything else unknown.
OccupancyGrid row_grid() {
  OccupancyGrid g = grid(20, 5, OccupancyGrid::kUnknown);
  for (int x : {2, 3, 7, 13}) g.at(x, 2) = 100;
  g.at(5, 2) = 0;  // a free cell inside a gap is a gap too
  for (int x = 14; x < 20; ++x) g.at(x, 2) = 0;
  return g;
}

const std::vector<Vector2d> kRowPolygon = {{0.0, 0.1}, {2.0, 0.1}, {2.0, 0.4}, {0.0, 0.4}};

std::set<std::pair<int, int>> row_cells(std::initializer_list<int> xs) {
  std::set<std::pair<int, int>> out;
  for (int x : xs) out.insert({x, 2});
  return out;
}

TEST(RowGaps, ClosesGapsUpToTheMaximumLength) {
  OccupancyGrid g = row_grid();
  ApplyResult r = apply_edit(RowGapEdit{kRowPolygon, 0.3, std::nullopt}, g);
  EXPECT_EQ(r.covered, 60u);  // rows 1-3
  EXPECT_EQ(r.changes.size(), 3u);
  EXPECT_EQ(cells_with(g, 100), row_cells({2, 3, 4, 5, 6, 7, 13}));

  g = row_grid();
  r = apply_edit(RowGapEdit{kRowPolygon, 0.5, std::nullopt}, g);
  EXPECT_EQ(r.changes.size(), 8u);
  EXPECT_EQ(cells_with(g, 100), row_cells({2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(cells_with(g, 0).size(), 6u);  // the open end 14-19 stays free

  g = row_grid();
  EXPECT_TRUE(apply_edit(RowGapEdit{kRowPolygon, 0.29, std::nullopt}, g).changes.empty());
}

TEST(RowGaps, OnlyInsideThePolygon) {
  OccupancyGrid g = row_grid();
  // x < 1.0: cell 13 is outside, so the gap 8-12 has no occupied end inside.
  const std::vector<Vector2d> short_poly = {{0.0, 0.1}, {1.0, 0.1}, {1.0, 0.4}, {0.0, 0.4}};
  (void)apply_edit(RowGapEdit{short_poly, 1.0, std::nullopt}, g);
  EXPECT_EQ(cells_with(g, 100), row_cells({2, 3, 4, 5, 6, 7, 13}));
}

TEST(RowGaps, ThresholdDecidesWhatIsOccupied) {
  OccupancyGrid g = grid(20, 5, OccupancyGrid::kUnknown);
  g.at(2, 2) = 65;
  g.at(5, 2) = 64;  // not occupied: no gap ends here
  g.at(8, 2) = 90;
  (void)apply_edit(RowGapEdit{kRowPolygon, 1.0, std::nullopt}, g);
  for (int x = 3; x < 8; ++x) EXPECT_EQ(g.at(x, 2), 100) << x;
  EXPECT_EQ(g.at(2, 2), 65);
  EXPECT_EQ(g.at(8, 2), 90);
}

TEST(RowGaps, DirectionFromThePolygonOrGiven) {
  // The row grid transposed: the row runs along y in column 2.
  OccupancyGrid g = grid(5, 20, OccupancyGrid::kUnknown);
  for (int y : {2, 3, 7, 13}) g.at(2, y) = 100;
  const std::vector<Vector2d> tall = {{0.1, 0.0}, {0.4, 0.0}, {0.4, 2.0}, {0.1, 2.0}};
  OccupancyGrid across = g;
  // Told the row runs along x, it finds no gaps: each lane across holds one occupied cell.
  EXPECT_TRUE(apply_edit(RowGapEdit{tall, 0.3, 0.0}, across).changes.empty());
  const ApplyResult r = apply_edit(RowGapEdit{tall, 0.3, std::nullopt}, g);
  EXPECT_EQ(r.changes.size(), 3u);
  for (int y = 2; y <= 7; ++y) EXPECT_EQ(g.at(2, y), 100) << y;
  EXPECT_EQ(g.at(2, 10), -1);
}

TEST(RowGaps, DiagonalRow) {
  // Occupied (2,2) and (6,6) on the diagonal, the cells between them unknown. Along 45°
  // their centres are 4 * sqrt(2) = 5.66 cells apart: a gap of 4.66 cells = 0.466 m.
  OccupancyGrid g = grid(10, 10, OccupancyGrid::kUnknown);
  g.at(2, 2) = g.at(6, 6) = 100;
  const std::vector<Vector2d> band = {{0.15, 0.2}, {0.2, 0.15}, {0.9, 0.85}, {0.85, 0.9}};
  OccupancyGrid short_gap = g;
  EXPECT_TRUE(apply_edit(RowGapEdit{band, 0.46, std::nullopt}, short_gap).changes.empty());
  (void)apply_edit(RowGapEdit{band, 0.47, std::nullopt}, g);
  for (int k = 3; k <= 5; ++k) EXPECT_EQ(g.at(k, k), 100) << k;
}

TEST(RowDirection, LongAxisOfThePolygon) {
  EXPECT_NEAR(row_direction(kRowPolygon), 0.0, 1e-12);
  const std::vector<Vector2d> tall = {{0.1, 0.0}, {0.4, 0.0}, {0.4, 2.0}, {0.1, 2.0}};
  EXPECT_NEAR(row_direction(tall), M_PI / 2, 1e-12);
  // A 3 m x 0.5 m rectangle turned by 30°, clockwise vertex order, far from the origin.
  const double a = M_PI / 6;
  const Vector2d d(std::cos(a), std::sin(a)), n(-d.y(), d.x()), o(500.0, -200.0);
  const std::vector<Vector2d> turned = {o, o + 0.5 * n, o + 0.5 * n + 3 * d, o + 3 * d};
  EXPECT_NEAR(row_direction(turned), a, 1e-9);
}

TEST(Values, NamesRoundTrip) {
  for (CellValue v : {CellValue::kOccupied, CellValue::kFree, CellValue::kUnknown}) {
    EXPECT_EQ(parse_value_name(value_name(v)), v);
  }
  EXPECT_FALSE(parse_value_name("full").has_value());
  EXPECT_EQ(cell_value(CellValue::kOccupied), 100);
  EXPECT_EQ(cell_value(CellValue::kFree), 0);
  EXPECT_EQ(cell_value(CellValue::kUnknown), -1);
}

}  // namespace
}  // namespace agrimap::edit
