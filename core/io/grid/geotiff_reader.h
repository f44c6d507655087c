// GeoTIFF (or any single-band raster GDAL opens) -> agrimap rasters: the inverse of
// geotiff_writer. GDAL headers stay in the .cpp.
//
// Image row 0 is the top of the raster, grid row 0 its bottom, so rows are flipped on reading.
// The geotransform must be the one grid_geotransform() writes: square cells, possibly rotated
// (no shear, no mirroring); other transforms are refused with a message naming the file.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::io {

// Band 1 of a raster with integer values 0..255, in grid order (row 0 at the bottom).
struct ByteRaster {
  GridGeometry geometry;
  std::vector<std::uint8_t> values;  // geometry.cell_count(), index = geometry.index(cx, cy)
  std::optional<int> nodata;         // the band's nodata value when it has one
  std::optional<GeoReference> geo;   // the CRS as WKT (and EPSG when GDAL names one)
};

// The grid geometry of a GDAL geotransform of a `width` x `height` raster; errors (plain text,
// no file name) for sheared, mirrored, non-square or non-finite transforms.
Expected<GridGeometry> geometry_from_geotransform(const std::array<double, 6>& gt, int width,
                                                  int height);

// Reads band 1. Errors name the file: cannot open, no band, non-integer band type, values
// outside 0..255.
Expected<ByteRaster> read_byte_raster(const std::string& path);

// Reads an occupancy GeoTIFF as geotiff_writer writes it: values 0..100 [%], the nodata value
// (or 255) unknown; any other value is an error naming the file.
Expected<OccupancyGrid> read_geotiff_grid(const std::string& path);

}  // namespace agrimap::io
