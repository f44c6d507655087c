// Free-space consistency of a scan with a submap: a beam cannot pass through a wall.
//
// The scan matchers score where a scan's returns land and never look at the beams that led
// there, so a pose that lays the returns on some other structure behind a wall can outscore
// the right one (CSAIL scan-only: scan 325 matched 1.7 m off, 68 % of its beams through
// walls the submap holds, against 5 % at the reference pose). Local SLAM uses this share to
// decide when to look for another pose.
//
// Written here, not taken from a library: it walks the submap's own cells at the step
// ProbabilityGrid::insert uses for free space, so "crossed" means the cells an insertion of
// this scan would mark free. PCL and OpenCV have ray walks, but on their own data structures.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/trajectory.h"
#include "probability_grid.h"

namespace agrimap::afpcp {

// Share of `returns` (base frame, [m]) whose beam from the sensor at `pose` (T_grid_base)
// crosses a cell the grid holds as occupied (probability above 0.5) more than `margin` [m]
// before the return; 0 without returns. The margin lets a return sit in or just behind the
// wall it hit.
double beam_conflict_share(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& returns,
                           const Pose2& pose, double margin);

}  // namespace agrimap::afpcp
