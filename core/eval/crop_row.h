// Crop-row map metrics of the afpcp greenhouse paper (Section 2.3.1, Fig. 10) on an occupancy
// grid: occupied pixels inside a row polygon, mapped row length and maximum gap length.
//
// The row axis is the principal axis of the polygon's cells (or given). Cells inside the
// polygon are binned along that axis in bins of `bin_width`; a bin is occupied when any of its
// cells is (the row's cross-section there has an occupied cell).
//
// Row length runs edge to edge: (last occupied bin - first occupied bin + 1) x bin width, what
// a ruler laid on the drawn map from one visible row end to the other reads. It is quantised to
// the bin: an object that reaches ~1 cm into a cell can occupy that whole cell (e.g. the
// 15 mm of support rod standing out of agrisim's rows), and whether it does depends on where
// the map's lattice falls. The occupancy values do not refine it: a mapped row's cells are
// saturated (afpcp_slam's maps clamp them at 0.1 / 0.9), so there is no sub-cell edge to
// interpolate; a finer length needs a finer map.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::eval {

// Occupancy threshold, bin width and optional row direction.
struct CropRowOptions {
  int occupied_threshold = 65;  // [%] a cell is occupied when its value >= this (Nav2's 0.65)
  double bin_width = 0.0;       // [m] along the row; 0 means the grid resolution
  std::optional<Eigen::Vector2d> axis;  // row direction in the map frame; default: principal
};

// The three Fig. 10 indicators of one row, plus the polygon's own extent.
struct CropRowMetrics {
  std::size_t occupied_cells = 0;  // "number of pixels in the crop row" (Fig. 10)
  std::size_t polygon_cells = 0;   // cells whose centre lies inside the polygon
  double row_length = 0.0;         // [m] first to last occupied bin, inclusive, times bin width
  double max_gap = 0.0;            // [m] longest run of empty bins between occupied ones
  double polygon_length = 0.0;     // [m] extent of the polygon's cells along the axis, in bins
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  // unit row direction used (map frame)
  std::vector<std::string> warnings;
};

// `polygon`: row outline in the grid's map frame [m], at least 3 vertices, either winding,
// implicitly closed. Cells count as inside when their centre is (crossing-number test).
// Errors: an invalid grid, a degenerate polygon or one that covers no cell centre.
Expected<CropRowMetrics> compute_crop_row_metrics(const OccupancyGrid& grid,
                                                  const std::vector<Eigen::Vector2d>& polygon,
                                                  const CropRowOptions& options = {});

// Crossing-number point-in-polygon test (points on an edge may go either way).
bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);

}  // namespace agrimap::eval
