// Path metrics of the UAV orchard-lane paper (Section 2.6, Tables 1, 4 and 5): the relative
// area of collision rAoC of a path swept by a circular tool (formulas 4-5), and the MAE and
// RMSE of a path's distance to reference centre lanes. All geometry in the map frame [m].
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "eval/grid_labels.h"
#include "eval/statistics.h"
#include "model/expected.h"

namespace agrimap::eval {

using Polyline = std::vector<Eigen::Vector2d>;  // map frame [m]

// Raster resolution and treatment of unlabelled area for the rAoC.
struct RaocOptions {
  // [m] cell size of the raster on which the buffered path is measured: a cell belongs to it
  // when its centre lies within w / 2 of the path. 2 cm keeps the area error of a 1.5 m tool
  // below about 1 %.
  double resolution = 0.02;
  // Covered cells outside the mask or on its unknown cells: counted as collision when true;
  // by default left out of both areas (and reported).
  bool outside_is_non_drivable = false;
};

// Formula 4: p_buff = p (+) c_w, the Minkowski sum of the path with a disc of diameter w.
// Formula 5: rAoC_w = area(p_buff n not_drivable) / area(p_buff).
struct RaocResult {
  double raoc = 0.0;            // [0, 1], times 100 for the paper's percent
  double covered_area = 0.0;    // [m^2] area(p_buff) that was evaluated
  double collision_area = 0.0;  // [m^2] area(p_buff n not_drivable)
  double outside_area = 0.0;    // [m^2] of p_buff outside the mask or unknown there
  double resolution = 0.0;      // [m] raster cell size used
  std::vector<std::string> warnings;
};
// `paths`: one or more polylines whose buffers are united (a single point is a disc);
// `tool_width` w [m] > 0; `non_drivable`: 1 where not drivable (from non_drivable_mask()).
// Errors: no path vertex, non-finite vertices, w or resolution <= 0, or nothing evaluated.
Expected<RaocResult> compute_raoc(const std::vector<Polyline>& paths, double tool_width,
                                  const BinaryMask& non_drivable, const RaocOptions& options = {});

// Sampling of the path and exclusion of samples far from every reference lane.
struct LaneDeviationOptions {
  double sample_spacing = 0.10;  // [m] the path is sampled at arc length 0, s, 2s, ...
  // [m] samples farther than this from every reference lane are left out (e.g. headland
  // turns without a reference) and counted.
  double max_distance = std::numeric_limits<double>::infinity();
};

// Table 5: MAE = mean and RMSE of the Euclidean distance from each path sample to the nearest
// point of any reference centre lane.
struct LaneDeviationResult {
  double mae = 0.0;            // [m]
  double rmse = 0.0;           // [m]
  Statistics distances;        // [m] all statistics; count = points evaluated
  std::size_t beyond_max = 0;  // samples left out by max_distance
  std::vector<std::string> warnings;
};
// Errors: no path or reference vertex, non-finite vertices, spacing <= 0, or every sample
// beyond max_distance.
Expected<LaneDeviationResult> compute_lane_deviation(const std::vector<Polyline>& paths,
                                                     const std::vector<Polyline>& reference_lanes,
                                                     const LaneDeviationOptions& options = {});

// Distance from p to the nearest point of a polyline [m] (a single vertex is a point);
// infinity for an empty polyline.
double distance_to_polyline(const Eigen::Vector2d& p, const Polyline& polyline);
// Points at arc length 0, spacing, 2 spacing, ... <= length along the polyline.
std::vector<Eigen::Vector2d> sample_polyline(const Polyline& polyline, double spacing);

}  // namespace agrimap::eval
