// OccupancyGrid -> GeoTIFF through GDAL's GTiff driver. GDAL headers stay in the .cpp.
//
// One Byte band: occupancy 0..100 [%] as is, unknown cells as the nodata value 255. Image
// row 0 is the grid's top row (largest y); the geotransform follows from the grid's origin
// pose and resolution (rotated when the origin has a yaw). The CRS is the grid's
// georeference (WKT first, else EPSG); without one the file gets a LOCAL_CS "map" in metres
// and an AGRIMAP_CRS_NOTE metadata item saying the map frame is not georeferenced.
// Provenance goes into AGRIMAP_* metadata items and TIFFTAG_SOFTWARE.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "io/provenance.h"
#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::io {

inline constexpr std::uint8_t kGeoTiffNoData = 255;

// GDAL geotransform of a grid written top row first: x = gt[0] + col gt[1] + row gt[2],
// y = gt[3] + col gt[4] + row gt[5] for pixel corner (col, row) [m].
std::array<double, 6> grid_geotransform(const GridGeometry& geometry);

// Writes atomically (temporary file beside `path`, then rename). Errors name the file and
// carry GDAL's message.
Status write_geotiff(const OccupancyGrid& grid, const std::string& path,
                     const ExportProvenance& provenance = {});

// The grid as a greyscale PNG (GDAL's PNG driver) with the Nav2 PGM's pixels (free white,
// occupied black, unknown grey, top row the largest y): a picture for reports and web pages,
// not a map file (no geometry). Atomic like write_geotiff.
Status write_map_png(const OccupancyGrid& grid, const std::string& path);

}  // namespace agrimap::io
