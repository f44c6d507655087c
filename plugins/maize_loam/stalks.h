// Maize stalk segmentation (Sec. 2.4) and parameterisation (Sec. 2.5.1): seeds in a thin slice
// above the local ground, clustered by DBSCAN and checked against the planting lines; region
// growing down and up from each seed (the box method or Jin et al.'s median direction); a
// RANSAC line per stalk that rejects leaf points. Level frame (ground_filter.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry_fit.h"
#include "ground_filter.h"

namespace agrimap::maize {

enum class GrowMethod { kBox, kMedianDirection };

struct StalkOptions {
  double seed_height = 0.27;         // [m] slice centre above the local ground plane
  double seed_thickness = 0.15;      // [m] (paper: 0.05, see the parameter's help)
  double eps = 0.1;                  // [m] DBSCAN R_eps
  int min_points = 3;                // DBSCAN R_MinPts (paper: 5, see the parameter's help)
  double max_seed_width = 0.12;      // [m] a wider cluster is a leaf or several plants
  bool check_rows = true;            // keep clusters on the planting lines
  double row_spacing = 0.6;          // [m] between planting lines (known from sowing)
  double row_tolerance = 0.12;       // [m] |offset| from the nearest planting line
  double max_row_angle = 1.5707963;  // [rad] rows searched within +-this of x (paper: 0)
  GrowMethod grow = GrowMethod::kBox;
  double box_size = 0.10;        // [m] box method: footprint of the slice under the seed
  double box_height = 0.05;      // [m] box method: its thickness
  double growth_radius = 0.05;   // [m] R_d, median-direction method
  double max_height = 1.0;       // [m] growing upwards stops there (leaves above)
  int max_gap = 2;               // empty steps (between rings) crossed before growing stops
  int min_stalk_points = 5;      // fewer: no stalk
  double line_threshold = 0.03;  // [m] RANSAC line inlier distance
  int line_iterations = 40;
  bool vertical_lines = true;   // the RANSAC line picks the inliers, the line stands straight up
  double max_line_tilt = 0.35;  // [rad] ~20 deg from vertical
  std::uint64_t seed = 1;
};

struct Stalk {
  Eigen::Vector3f seed = Eigen::Vector3f::Zero();  // [m] the seed cluster's centre
  std::vector<int> points;                         // indices of the line's inliers
  Line line;                                       // point at the seed height
  double z_min = 0.0, z_max = 0.0;                 // [m] extent of the inliers
};

struct StalkResult {
  std::vector<Eigen::Vector3f> seed_points;  // the slice's points
  std::vector<Stalk> stalks;
  int clusters = 0;   // DBSCAN clusters in the slice
  int off_rows = 0;   // rejected by the planting-line check
  int too_small = 0;  // grew fewer than min_stalk_points or no line
};

// `level`: the ROI cloud; `ground`: its filter result (non-ground points are searched).
StalkResult find_stalks(const Cloud& level, const GroundResult& ground, const StalkOptions& o);

// Planting lines in the level frame: direction `angle` [rad] from x, and the lines at
// -sin(angle) x + cos(angle) y = offset + k spacing.
struct PlantingLines {
  double angle = 0.0;
  double offset = 0.0;  // [m]
};

// The planting lines that most cluster centres lie near, by voting over every centre and over
// directions within +-max_angle [rad] of x (0: the rows run along x, the paper's case);
// centres within tolerance of them keep `on_row` = true.
PlantingLines fit_planting_lines(const std::vector<Eigen::Vector3f>& centres, double spacing,
                                 double tolerance, double max_angle, std::vector<bool>* on_row);

}  // namespace agrimap::maize
