// The grid map (paper Sec. 2.3): per cell the share of non-ground points, a point being
// non-ground when it lies more than height_threshold above the cloth, as occupancy 0..100 %
// (cells without points unknown), in the cloud's CRS (map frame = CRS coordinates).
#pragma once

#include "csf.h"
#include "model/cloud.h"
#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::uav {

struct GridOptions {
  // [m] cell edge. The paper does not state it; 0.1 m is the label rasters' cell, holds ~7
  // points at the berry field's 700 points/m^2 and resolves a 0.2 m crop row in two cells.
  double cell_size = 0.1;
  double height_threshold = 0.2;  // [m] above the cloth: non-ground (paper)
  // [0..1] share of a cell's points above height_threshold at which it is 100 % occupied: the
  // ratios are normalised by it and capped (paper: "normalised"). 1: the plain ratio. Below 1
  // a porous canopy, through which the survey also sees the ground, still blocks its cells.
  double full_ratio = 1.0;
};

// Map-frame (CRS) x y of a cloud point [CRS units]; the cloud's local frame without a CRS.
Eigen::Vector2d to_map(const CloudGeoref& georef, float x, float y);

// Errors: no finite point, a grid of more than 4e8 cells (~3.6 GB with the structure step's
// rasters), full_ratio outside (0, 1].
Expected<OccupancyGrid> build_grid_map(const PointCloudFrame& cloud, const csf::Cloth& cloth,
                                       const GridOptions& options);

}  // namespace agrimap::uav
