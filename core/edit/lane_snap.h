// Snapping a dragged lane-graph node to the lane centre of a structure map: the ridge of the
// free space's distance field (the medial axis uav_lanes' topology step routes along), found
// as the free cell with the largest clearance within a radius.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/occupancy_grid.h"

namespace agrimap::edit {

// The centre of the free cell (value 0) within `radius` [m] of `p` (map frame [m]) that is
// farthest from any non-free cell or the grid's edge, counting clearance up to `max_clearance`
// [m]; among equals the one nearest `p`. nullopt: no free cell within the radius.
std::optional<Eigen::Vector2d> snap_to_ridge(const OccupancyGrid& map, const Eigen::Vector2d& p,
                                             double radius, double max_clearance = 2.0);

}  // namespace agrimap::edit
