// The one declaration of every parameter of the afpcp_slam plugin, bound to a plain struct.
// The afpcp pipeline and its control group (cartographer2d) share this table; they differ
// only in the defaults of the three stage switches (height_filter, ring_selection, deskew).
#pragma once

#include <memory>
#include <string>

#include "pipeline/param_table.h"

namespace agrimap::afpcp {

// Which stages the variant runs by default.
enum class Variant { kAfpcp, kControlGroup };

struct Config {
  // roi: the paper's LiDAR region of interest (Sec. 2.2.1).
  double sensor_height;        // [m] LiDAR origin above base_link (the floor)
  bool height_filter;          // keep only min_height <= z_base <= max_height
  double min_height;           // [m] in the base (floor) frame
  double max_height;           // [m] in the base (floor) frame
  double range_min;            // [m] horizontal range from the sensor
  double range_max;            // [m] horizontal range from the sensor
  std::string ring_selection;  // "all" rings, or the one "horizontal" ring (2D laser)
  // deskew: formulas 5-6b.
  bool deskew;       // undo the motion during the sweep with wheel odometry
  double scan_time;  // [s] duration of one sweep
  // projection: formulas 1-4.
  int angular_bins;  // bins over 2 pi; r = 2 pi / angular_bins [rad]
  // local_slam: Cartographer-style local trajectory builder.
  double resolution;                // [m/cell] submap grid
  double voxel_size;                // [m] scan point voxel filter before matching
  double hit_probability;           // probability a hit makes of an unknown cell
  double miss_probability;          // probability a miss makes of an unknown cell
  int scans_per_submap;             // insertions before the next submap starts
  double missing_data_ray_length;   // [m] free ray for beams without a return
  bool use_odometry;                // odometry motion as the prediction (else constant pose)
  bool online_correlative;          // real-time correlative matching before Ceres
  bool csm_branch_and_bound;        // search the correlative window by branch and bound
  std::string match_score;          // "probability" (Cartographer) or "likelihood" field
  double likelihood_sigma;          // [m] of the likelihood field
  double likelihood_unknown;        // its score in space not seen as free
  double csm_conflict_share;        // beams through walls that trigger another search
  int csm_conflict_alternatives;    // poses that search tries
  double csm_linear_window;         // [m] +- search in x and y
  double csm_angular_window;        // [deg] +- search in yaw
  double csm_translation_cost;      // score penalty per m of offset from the prediction
  double csm_rotation_cost;         // score penalty per rad of offset from the prediction
  double ceres_occupied_weight;     // weight of the occupied-space cost
  double ceres_translation_weight;  // weight pulling x, y to the prediction
  double ceres_rotation_weight;     // weight pulling yaw to the correlative result
  int ceres_iterations;             // maximum solver iterations
  double motion_filter_distance;    // [m] insert when moved farther
  double motion_filter_angle;       // [deg] insert when turned more
  double motion_filter_time;        // [s] insert when this long since the last insertion
  // global_slam: pose graph and loop closure.
  bool loop_closure;                     // search loop closures (else only assemble local SLAM)
  double loop_min_score;                 // branch-and-bound acceptance score in [0, 1]
  double loop_linear_window;             // [m] +- search in x and y
  double loop_angular_window;            // [deg] +- search in yaw
  double loop_max_distance;              // [m] node-to-submap distance for a search
  int loop_branch_depth;                 // precomputed grid levels (window 2^(depth-1) cells)
  int loop_node_stride;                  // try every n-th node
  int loop_rounds;                       // search-and-optimise rounds
  double constraint_translation_weight;  // [1/m] sqrt-information of constraints
  double constraint_rotation_weight;     // [1/rad]
  double loop_huber_scale;               // Huber loss scale of loop-closure residuals
  int optimization_iterations;           // Ceres iterations of the sparse pose adjustment
  // map.
  double map_resolution;        // [m/cell] of the final OccupancyGrid
  double map_hit_probability;   // hit update of the final map
  double map_miss_probability;  // miss update of the final map
};

// The table with the defaults of `variant`.
std::shared_ptr<const pipeline::ParamTable<Config>> param_table(Variant variant);

}  // namespace agrimap::afpcp
