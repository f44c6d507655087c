// 2D occupancy grid in the nav_msgs/OccupancyGrid convention, and the raster geometry it shares
// with other grids (label rasters, masks).
//
// Cells are row-major: index = cy * width + cx, cx along the grid's +x axis, cy along its +y
// axis. `origin` is the pose of the outer corner of cell (0, 0) in the map frame, so the centre
// of cell (cx, cy) is origin * ((cx + 0.5) r, (cy + 0.5) r) with r the resolution [m/cell].
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/trajectory.h"

namespace agrimap {

// Size, cell size and placement of a raster in the map frame.
struct GridGeometry {
  int width = 0;             // cells along the grid's x axis
  int height = 0;            // cells along the grid's y axis
  double resolution = 0.05;  // [m/cell]
  Pose2 origin;              // map-frame pose of the corner of cell (0, 0) [m, rad]

  std::size_t cell_count() const {
    return static_cast<std::size_t>(width > 0 ? width : 0) *
           static_cast<std::size_t>(height > 0 ? height : 0);
  }
  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  // Row-major index of a cell; the cell must be inside.
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(cx);
  }
  // Map-frame point [m] -> grid-frame point in cell units (continuous; floor gives the cell).
  Eigen::Vector2d world_to_grid(const Eigen::Vector2d& p_map) const;
  // Map-frame point [m] -> the cell that contains it (may be outside the grid: check contains).
  Eigen::Vector2i world_to_cell(const Eigen::Vector2d& p_map) const;
  // Centre of a cell in the map frame [m].
  Eigen::Vector2d cell_centre(int cx, int cy) const;
  bool operator==(const GridGeometry& o) const;
  bool operator!=(const GridGeometry& o) const { return !(*this == o); }
};

// Placeholder georeference: the map frame is a projected CRS given by WKT and/or EPSG code.
// core/io turns it into a GDAL spatial reference when exporting GeoTIFF.
struct GeoReference {
  std::string wkt;  // OGC WKT of the CRS, empty when only the EPSG code is known
  int epsg = 0;     // EPSG code, 0 when unknown
};

// Occupancy probability per cell: -1 unknown, 0 free ... 100 occupied [%], as nav_msgs.
struct OccupancyGrid {
  static constexpr std::int8_t kUnknown = -1;

  std::string frame_id = "map";  // frame of `geometry.origin`
  double stamp = 0.0;            // [s] time the map was made
  GridGeometry geometry;
  std::vector<std::int8_t> data;  // row-major, geometry.cell_count() values
  std::optional<GeoReference> geo;

  // An all-unknown grid of the given geometry.
  static OccupancyGrid make(const GridGeometry& geometry, std::int8_t fill = kUnknown);
  int width() const { return geometry.width; }
  int height() const { return geometry.height; }
  double resolution() const { return geometry.resolution; }  // [m/cell]
  // True when data holds exactly one value in [-1, 100] per cell.
  bool valid() const;
  // Value of a cell; the cell must be inside.
  std::int8_t at(int cx, int cy) const { return data[geometry.index(cx, cy)]; }
  std::int8_t& at(int cx, int cy) { return data[geometry.index(cx, cy)]; }
  // Value at a map-frame point [m], or kUnknown outside the grid.
  std::int8_t value_at(const Eigen::Vector2d& p_map) const;
};

// Approximate memory of a grid [bytes], used by the step cache's budget.
std::size_t product_bytes(const OccupancyGrid& grid);

}  // namespace agrimap
