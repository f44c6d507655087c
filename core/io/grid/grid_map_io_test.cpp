// Nav2 map YAML reading: a written map reads back cell for cell, Nav2's modes and thresholds,
// and errors that name the file and key.
#include "io/grid/grid_map_io.h"

#include <gtest/gtest.h>

#include "io/io_test_util.h"

namespace agrimap::io {
namespace {

OccupancyGrid rotated_grid() {
  GridGeometry g;
  g.width = 5;
  g.height = 3;
  g.resolution = 0.25;
  g.origin = {-3.5, 2.0, 0.3};
  OccupancyGrid grid = OccupancyGrid::make(g);
  for (std::size_t i = 0; i < grid.data.size(); ++i) {
    grid.data[i] = static_cast<std::int8_t>(i % 3 == 0 ? 100 : (i % 3 == 1 ? 0 : -1));
  }
  return grid;
}

TEST(Nav2MapRead, WrittenMapReadsBackCellForCell) {
  const std::string dir = test::temp_dir("nav2_read");
  const OccupancyGrid grid = rotated_grid();
  ASSERT_TRUE(write_nav2_map(grid, dir + "/m").ok());
  auto back = read_nav2_map(dir + "/m.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->geometry, grid.geometry);
  EXPECT_EQ(back->data, grid.data);
}

TEST(Nav2MapRead, FollowsModeNegateAndThresholds) {
  Nav2MapParams p;
  EXPECT_EQ(nav2_occupancy(0, p), 100);
  EXPECT_EQ(nav2_occupancy(254, p), 0);
  EXPECT_EQ(nav2_occupancy(205, p), -1);
  p.negate = true;
  EXPECT_EQ(nav2_occupancy(0, p), 0);
  EXPECT_EQ(nav2_occupancy(255, p), 100);
  p = {};
  p.mode = "scale";
  p.free_thresh = 0.2;
  p.occupied_thresh = 0.6;
  // occ = (255 - 153) / 255 = 0.4: half way between the thresholds.
  EXPECT_EQ(nav2_occupancy(153, p), 50);
  p.mode = "raw";
  EXPECT_EQ(nav2_occupancy(42, p), 42);
  EXPECT_EQ(nav2_occupancy(200, p), -1);
}

TEST(Nav2MapRead, ErrorsNameTheFileAndKey) {
  const std::string dir = test::temp_dir("nav2_read_errors");
  ASSERT_TRUE(write_nav2_map(rotated_grid(), dir + "/m").ok());
  const std::string y = dir + "/bad.yaml";
  test::write_bytes(y, "image: m.pgm\norigin: [0, 0, 0]\n");
  EXPECT_EQ(read_nav2_map(y).error(), y + ": missing key 'resolution'");
  test::write_bytes(y, "image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n");
  EXPECT_EQ(read_nav2_map(y).error(), y + ": key 'resolution' must be a number");
  test::write_bytes(y, "image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n");
  EXPECT_EQ(read_nav2_map(y).error(), y + ": key 'origin' must be [x, y, yaw]");
  test::write_bytes(y, "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: fancy\n");
  EXPECT_EQ(read_nav2_map(y).error(),
            y + ": key 'mode' must be trinary, scale or raw, not 'fancy'");
  test::write_bytes(y, "image: gone.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(read_nav2_map(y).error(), y + ": image: " + dir + "/gone.pgm: cannot open");
  EXPECT_EQ(read_nav2_map(dir + "/none.yaml").error(), dir + "/none.yaml: cannot open");
}

}  // namespace
}  // namespace agrimap::io
