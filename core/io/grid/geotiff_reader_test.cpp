// GeoTIFF reading: what geotiff_writer writes reads back with geometry, values and CRS;
// transforms it cannot represent and non-occupancy values are refused by name.
#include "io/grid/geotiff_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/grid/geotiff_writer.h"
#include "io/io_test_util.h"

namespace agrimap::io {
namespace {

OccupancyGrid sample(double yaw) {
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  g.resolution = 0.5;
  g.origin = {500000.0, 4649776.0, yaw};
  OccupancyGrid grid = OccupancyGrid::make(g);
  const std::int8_t values[12] = {0, 100, -1, 50, 10, 70, 19, 20, 100, 100, 0, -1};
  grid.data.assign(values, values + 12);
  return grid;
}

TEST(GeoTiffRead, WrittenGridReadsBackWithItsCrs) {
  const std::string dir = test::temp_dir("geotiff_read");
  for (double yaw : {0.0, 0.7, -2.5}) {
    OccupancyGrid grid = sample(yaw);
    grid.geo = GeoReference{"", 32633};
    ASSERT_TRUE(write_geotiff(grid, dir + "/g.tif").ok());
    auto back = read_geotiff_grid(dir + "/g.tif");
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->data, grid.data) << yaw;
    EXPECT_EQ(back->geometry.width, 4);
    EXPECT_NEAR(back->geometry.resolution, 0.5, 1e-12);
    EXPECT_NEAR(back->geometry.origin.x, grid.geometry.origin.x, 1e-6);
    EXPECT_NEAR(back->geometry.origin.y, grid.geometry.origin.y, 1e-6);
    EXPECT_NEAR(back->geometry.origin.yaw, yaw, 1e-12);
    ASSERT_TRUE(back->geo.has_value());
    EXPECT_EQ(back->geo->epsg, 32633);
  }
}

TEST(GeoTiffRead, LocalMapHasNoGeoreference) {
  const std::string dir = test::temp_dir("geotiff_read_local");
  ASSERT_TRUE(write_geotiff(sample(0.0), dir + "/g.tif").ok());
  auto back = read_byte_raster(dir + "/g.tif");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_FALSE(back->geo.has_value());
  EXPECT_EQ(back->nodata, 255);
  EXPECT_EQ(back->values[back->geometry.index(2, 0)], 255);  // the unknown cell
}

TEST(GeoTiffRead, RefusesShearAndNamesTheFile) {
  EXPECT_FALSE(geometry_from_geotransform({0, 1, 0.3, 0, 0, -1}, 2, 2).ok());
  EXPECT_FALSE(geometry_from_geotransform({0, 1, 0, 0, 0, 1}, 2, 2).ok());  // mirrored
  EXPECT_FALSE(geometry_from_geotransform({0, 1, 0, 0, 0, -2}, 2, 2).ok());
  auto g = geometry_from_geotransform({10, 0.5, 0, 20, 0, -0.5}, 4, 6);
  ASSERT_TRUE(g.ok());
  EXPECT_DOUBLE_EQ(g->origin.x, 10.0);
  EXPECT_DOUBLE_EQ(g->origin.y, 17.0);  // the bottom edge
  const std::string missing = "/nonexistent/map.tif";
  EXPECT_EQ(read_geotiff_grid(missing).error().rfind(missing + ": cannot open as a raster", 0), 0u);
}

}  // namespace
}  // namespace agrimap::io
