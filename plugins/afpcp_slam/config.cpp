#include "config.h"

#include <vector>

namespace agrimap::afpcp {

using pipeline::Issue;

namespace {

using C = Config;
using L = LocalSlamOptions;
using G = GlobalSlamOptions;

// The cloud stages: ROI, deskew, projection.
void declare_cloud_stages(pipeline::ParamTable<Config>& t) {
  t.param("sensor_height", "Sensor height")
      .range(0.0, 5.0)
      .unit("m")
      .help("LiDAR origin above base_link (the floor); heights are measured from there.")
      .bind(&C::roi, &RoiOptions::sensor_height);
  t.param("height_filter", "Height band")
      .help(
          "Keep only points between min_height and max_height (AF-PCP); the control group keeps "
          "every height.")
      .bind(&C::roi, &RoiOptions::height_filter);
  t.param("min_height", "Minimum height")
      .range(-5.0, 10.0)
      .unit("m")
      .help("Lowest point kept, above the floor (paper: 0.5).")
      .bind(&C::roi, &RoiOptions::min_height);
  t.param("max_height", "Maximum height")
      .range(-5.0, 10.0)
      .unit("m")
      .help("Highest point kept, above the floor (paper: 1.5).")
      .bind(&C::roi, &RoiOptions::max_height);
  // The range band is read by the ROI, the projection and local SLAM's scan conversion.
  t.param("range_min", "Minimum range")
      .range(0.0, 100.0)
      .unit("m")
      .help("Closer points (horizontal range from the sensor) are dropped.")
      .bind(&C::roi, &RoiOptions::range_min)
      .bind(&C::projection, &ProjectionOptions::range_min)
      .bind(&C::local, &L::range_min);
  t.param("range_max", "Maximum range")
      .range(0.1, 200.0)
      .unit("m")
      .help("Farther points (horizontal range from the sensor) are dropped.")
      .bind(&C::roi, &RoiOptions::range_max)
      .bind(&C::projection, &ProjectionOptions::range_max)
      .bind(&C::local, &L::range_max);
  t.param("ring_selection", "Rings")
      .choices({"all", "horizontal"})
      .help(
          "'all' rings (AF-PCP) or only the ring nearest 0 deg elevation, what a 2D laser at "
          "sensor height sees (control group).")
      .bind(&C::roi, &RoiOptions::rings);
  t.param("deskew", "Motion deskew")
      .help(
          "Move every point into the base frame at the sweep start with linearly interpolated "
          "wheel odometry (formulas 5-6b).")
      .bind(&C::deskew, &DeskewOptions::enabled);
  t.param("scan_time", "Scan time")
      .range(0.001, 1.0)
      .unit("s")
      .help("Duration of one sweep (paper: 0.1); odometry must cover it.")
      .bind(&C::deskew, &DeskewOptions::scan_time)
      .bind(&C::projection, &ProjectionOptions::scan_time);
  t.param("angular_bins", "Angular bins")
      .range(90, 14400)
      .help("Bins of the vertical projection over 360 deg (formula 4, paper: 1800).")
      .bind(&C::projection, &ProjectionOptions::angular_bins);
}

// Local SLAM: submaps, matching and the motion filter.
void declare_local_slam(pipeline::ParamTable<Config>& t) {
  t.param("resolution", "Submap resolution")
      .range(0.01, 1.0)
      .unit("m")
      .help("Cell size of the local submaps.")
      .bind(&C::local, &L::resolution);
  t.param("voxel_size", "Scan voxel size")
      .range(0.0, 1.0)
      .unit("m")
      .help("Scan points are merged per voxel before matching and insertion; 0 keeps all.")
      .bind(&C::local, &L::voxel_size);
  t.param("hit_probability", "Hit probability")
      .range(0.5, 0.99)
      .help("Occupancy a hit gives an unknown cell (odds multiply on later hits).")
      .bind(&C::local, &L::hit_probability);
  t.param("miss_probability", "Miss probability")
      .range(0.01, 0.5)
      .help("Occupancy a miss gives an unknown cell (odds multiply on later misses).")
      .bind(&C::local, &L::miss_probability);
  t.param("scans_per_submap", "Scans per submap")
      .range(1, 10000)
      .help("Insertions into a submap before the next one starts; two are active.")
      .bind(&C::local, &L::scans_per_submap);
  t.param("missing_data_ray_length", "Missing-data ray")
      .range(0.0, 100.0)
      .unit("m")
      .help("Free-space ray inserted for a beam without a return; 0 inserts none.")
      .bind(&C::local, &L::missing_data_ray_length);
  t.param("use_odometry", "Odometry prior")
      .help("Predict each pose with the odometry motion since the previous frame.")
      .bind(&C::local, &L::use_odometry);
  t.param("online_correlative", "Real-time correlative matching")
      .help("Search a window around the prediction before the Ceres refinement.")
      .bind(&C::local, &L::online_correlative);
  t.param("csm_branch_and_bound", "Branch-and-bound window search")
      .help(
          "Search the correlative window exactly by branch and bound on precomputed max grids "
          "(for wide windows, e.g. scan-only logs); the match, not the prediction, then anchors "
          "the Ceres translation term.")
      .bind(&C::local, &L::correlative_branch_and_bound);
  t.param("match_score", "Match score")
      .choices({"probability", "likelihood"})  // MatchScore's order
      .help(
          "What the scan matchers score a point by: the cell's 'probability' (Cartographer), or "
          "a 'likelihood' field of the distance to the nearest occupied cell (Olson), for logs "
          "that keep only a scan every 0.5-1 m.")
      .bind(&C::local, &L::match_score);
  t.param("likelihood_sigma", "Likelihood sigma")
      .range(0.001, 1.0)
      .unit("m")
      .help(
          "Standard deviation of the likelihood field around occupied cells. About the gap "
          "between neighbouring beams 9 m away (0.15 m for 1 deg beams, 0.075 m for 0.5 deg): a "
          "wall seen at a glancing angle is a row of isolated hits, and a narrower field leaves "
          "the gaps scoring nothing.")
      .bind(&C::local, &L::likelihood_sigma)
      .bind(&C::global, &G::rematch_sigma);
  t.param("likelihood_unknown", "Likelihood unknown score")
      .range(0.0, 1.0)
      .help(
          "Score of a point in space the submap has not seen as free (free space scores 0): "
          "keeps scans from being pulled back into the mapped area.")
      .bind(&C::local, &L::likelihood_unknown);
  t.param("csm_conflict_share", "Beam conflict share")
      .range(0.0, 1.0)
      .help(
          "With branch and bound: when more than this share of a matched scan's beams would "
          "pass through walls of the submap, search for other poses and keep the one with the "
          "best score times free share; 1 turns it off.")
      .bind(&C::local, &L::conflict_share);
  t.param("csm_conflict_alternatives", "Conflict alternatives")
      .range(0, 8)
      .help(
          "How many other poses that search tries (each outside 0.3 m / 10 deg of the ones "
          "before).")
      .bind(&C::local, &L::conflict_alternatives);
  t.param("csm_linear_window", "CSM linear window")
      .range(0.0, 5.0)
      .unit("m")
      .help("Half size of the correlative search in x and y.")
      .bind(&C::local, &L::correlative, &CorrelativeOptions::linear_window);
  t.param("csm_angular_window", "CSM angular window")
      .range(0.0, 180.0)
      .degrees()
      .help("Half size of the correlative search in yaw.")
      .bind(&C::local, &L::correlative, &CorrelativeOptions::angular_window);
  t.param("csm_translation_cost", "CSM translation cost")
      .range(0.0, 100.0)
      .unit("1/m")
      .help("Score penalty per metre away from the prediction.")
      .bind(&C::local, &L::correlative, &CorrelativeOptions::translation_cost);
  t.param("csm_rotation_cost", "CSM rotation cost")
      .range(0.0, 100.0)
      .unit("1/rad")
      .help("Score penalty per radian away from the prediction.")
      .bind(&C::local, &L::correlative, &CorrelativeOptions::rotation_cost);
  // The occupied-space weight and the iteration limit also hold for the Ceres refinement of
  // every loop closure (global SLAM).
  t.param("ceres_occupied_weight", "Occupied-space weight")
      .range(0.0, 1e6)
      .help("Weight of the occupied-space cost (bicubic grid).")
      .bind(&C::local, &L::ceres, &CeresMatchOptions::occupied_weight)
      .bind(&C::global, &G::refine, &CeresMatchOptions::occupied_weight);
  t.param("ceres_translation_weight", "Translation weight")
      .range(0.0, 1e6)
      .help("Weight pulling x, y towards the odometry prediction.")
      .bind(&C::local, &L::ceres, &CeresMatchOptions::translation_weight);
  t.param("ceres_rotation_weight", "Rotation weight")
      .range(0.0, 1e6)
      .help("Weight pulling yaw towards the correlative result.")
      .bind(&C::local, &L::ceres, &CeresMatchOptions::rotation_weight);
  t.param("ceres_iterations", "Ceres iterations")
      .range(1, 1000)
      .help("Maximum iterations of the Ceres scan matcher.")
      .bind(&C::local, &L::ceres, &CeresMatchOptions::max_iterations)
      .bind(&C::global, &G::refine, &CeresMatchOptions::max_iterations);
  t.param("motion_filter_distance", "Motion filter distance")
      .range(0.0, 100.0)
      .unit("m")
      .help("A scan is inserted when the robot moved farther since the last insertion.")
      .bind(&C::local, &L::motion_filter_distance);
  t.param("motion_filter_angle", "Motion filter angle")
      .range(0.0, 180.0)
      .degrees()
      .help("A scan is inserted when the robot turned more since the last insertion.")
      .bind(&C::local, &L::motion_filter_angle);
  t.param("motion_filter_time", "Motion filter time")
      .range(0.0, 3600.0)
      .unit("s")
      .help("A scan is inserted when this long has passed since the last insertion.")
      .bind(&C::local, &L::motion_filter_time);
}

// Global SLAM (pose graph, loop closure) and the final map.
void declare_global_slam(pipeline::ParamTable<Config>& t) {
  t.param("loop_closure", "Loop closure")
      .help("Search loop closures by branch and bound; off only assembles local SLAM.")
      .bind(&C::global, &G::loop_closure);
  t.param("loop_min_score", "Loop minimum score")
      .range(0.0, 1.0)
      .help("Mean probability of the matched points a loop closure needs.")
      .bind(&C::global, &G::search, &BranchAndBoundOptions::min_score);
  t.param("loop_linear_window", "Loop linear window")
      .range(0.0, 50.0)
      .unit("m")
      .help("Half size of the loop-closure search in x and y.")
      .bind(&C::global, &G::search, &BranchAndBoundOptions::linear_window);
  t.param("loop_angular_window", "Loop angular window")
      .range(0.0, 180.0)
      .degrees()
      .help("Half size of the loop-closure search in yaw.")
      .bind(&C::global, &G::search, &BranchAndBoundOptions::angular_window);
  t.param("manual_linear_window", "Manual closure linear window")
      .range(0.0, 10.0)
      .unit("m")
      .help(
          "Half size in x and y of the search around an operator's placement of a scan over a "
          "submap (a manual loop closure): how far off the placement may be.")
      .bind(&C::global, &G::manual_window, &BranchAndBoundOptions::linear_window);
  t.param("manual_angular_window", "Manual closure angular window")
      .range(0.0, 180.0)
      .degrees()
      .help("Half size in yaw of the search around an operator's placement.")
      .bind(&C::global, &G::manual_window, &BranchAndBoundOptions::angular_window);
  t.param("loop_max_distance", "Loop search distance")
      .range(0.0, 1000.0)
      .unit("m")
      .help("Submaps whose origin is farther from the node are not searched.")
      .bind(&C::global, &G::max_distance);
  t.param("loop_branch_depth", "Branch-and-bound depth")
      .range(1, 12)
      .help("Levels of the precomputed max grids.")
      .bind(&C::global, &G::branch_depth);
  t.param("loop_node_stride", "Loop node stride")
      .range(1, 1000)
      .help("Only every n-th node is matched against finished submaps.")
      .bind(&C::global, &G::node_stride);
  t.param("loop_rounds", "Loop search rounds")
      .range(1, 20)
      .help(
          "Search, optimise, and search again from the optimised poses, until a round finds "
          "nothing new or this many rounds ran.")
      .bind(&C::global, &G::rounds);
  t.param("constraint_translation_weight", "Constraint translation weight")
      .range(0.0, 1e6)
      .unit("1/m")
      .help("Square root information of constraint translations.")
      .bind(&C::global, &G::translation_weight);
  t.param("constraint_rotation_weight", "Constraint rotation weight")
      .range(0.0, 1e6)
      .unit("1/rad")
      .help("Square root information of constraint rotations.")
      .bind(&C::global, &G::rotation_weight);
  t.param("loop_huber_scale", "Huber scale")
      .range(0.0, 1e6)
      .help("Scale of the Huber loss on loop-closure residuals.")
      .bind(&C::global, &G::huber_scale);
  t.param("optimization_iterations", "Optimisation iterations")
      .range(1, 1000)
      .help("Ceres iterations of the sparse pose adjustment.")
      .bind(&C::global, &G::iterations);
  t.param("map_resolution", "Map resolution")
      .range(0.01, 1.0)
      .unit("m")
      .help("Cell size of the final occupancy grid.")
      .bind(&C::map, &MapOptions::resolution);
  t.param("map_hit_probability", "Map hit probability")
      .range(0.5, 0.99)
      .help(
          "Occupancy a hit gives an unknown cell of the final map (one hit makes it occupied "
          "under Nav2's 0.65).")
      .bind(&C::map, &MapOptions::hit_probability);
  t.param("map_miss_probability", "Map miss probability")
      .range(0.01, 0.5)
      .help(
          "Occupancy a miss gives an unknown cell of the final map (four misses make it free "
          "under Nav2's 0.196).")
      .bind(&C::map, &MapOptions::miss_probability);
}

// Issue 21: how sure each match is, the doubtful stretches, re-matching a doubtful node, and
// the planted failure that tests it.
void declare_match_quality(pipeline::ParamTable<Config>& t) {
  t.param("doubt_min_margin", "Doubtful margin")
      .range(-1.0, 1.0)
      .help(
          "A node is doubtful when its match scores less than this above the best pose outside "
          "0.3 m / 10 deg of it (branch-and-bound matches only).")
      .bind(&C::global, &G::doubt, &DoubtOptions::min_margin)
      .bind(&C::local, &L::doubt, &DoubtOptions::min_margin);
  t.param("doubt_max_conflict_share", "Doubtful beam conflicts")
      .range(0.0, 1.0)
      .help("A node is doubtful when more than this share of its beams cross submap walls.")
      .bind(&C::global, &G::doubt, &DoubtOptions::max_conflict_share)
      .bind(&C::local, &L::doubt, &DoubtOptions::max_conflict_share);
  t.param("doubtful_hold", "Hold after a doubtful match")
      .help(
          "Without odometry: after a doubtful match, predict the next scan at its pose instead "
          "of repeating its motion (constant velocity spins a wrong turn on).")
      .bind(&C::local, &L::doubtful_hold);
  t.param("branch_frames", "Follow the runner-up of a doubtful match")
      .range(0, 100)
      .help(
          "After a doubtful match, also run local SLAM on from its runner-up pose (the best pose "
          "outside 0.3 m / 10 deg of it) for this many frames, and take the runner-up when its "
          "matches of those frames score higher on average by more than doubt_min_margin. 0: "
          "off.")
      .bind(&C::local, &L::branch_frames);
  t.param("keep_out_score", "Keep a misfit scan out of the submaps")
      .range(0.0, 1.0)
      .help(
          "A doubtful match scoring under this share of the median score of the last 20 nodes "
          "keeps its scan out of the submaps (its node and pose stay; never two in a row): a "
          "scan that fits nowhere would put what it sees into the submap at a wrong angle for "
          "the next scans to inherit. 0: off. The CARMEN presets use 0.6 (edmonton 1.67 -> "
          "0.42 m, no shared log worse; docs/benchmarks/afpcp.md).")
      .bind(&C::local, &L::keep_out_score);
  t.param("rematch_doubtful", "Re-match doubtful nodes")
      .help(
          "After the loop rounds, match each doubtful node again against its neighbours' scans "
          "at their optimised poses (without its own) and keep a confident result.")
      .bind(&C::global, &G::rematch_doubtful);
  t.param("rematch_neighbours", "Re-match neighbours")
      .range(1, 100)
      .help("Nodes before and after a doubtful node whose scans it is matched against.")
      .bind(&C::global, &G::rematch_neighbours);
  t.param("loop_likelihood", "Loop closure on the likelihood field")
      .help(
          "Score loop closures on each finished submap's likelihood field (likelihood_sigma) "
          "instead of its probabilities; loop_min_score is then a mean likelihood. For large "
          "halls seen by sparse beams, whose young submaps never reach a mean probability of "
          "0.55.")
      .bind(&C::global, &G::loop_likelihood);
  t.param("plant_failure_scan", "Planted failure scan")
      .range(-1, 1000000)
      .help(
          "Test hook: the match of this frame is moved by plant_failure_distance forward and "
          "plant_failure_angle, and local SLAM goes on from there. -1: none.")
      .bind(&C::local, &L::plant, &PlantedFailure::scan);
  t.param("plant_failure_distance", "Planted failure distance")
      .range(-10.0, 10.0)
      .unit("m")
      .help("How far forward the planted failure moves its match.")
      .bind(&C::local, &L::plant, &PlantedFailure::distance);
  t.param("plant_failure_angle", "Planted failure angle")
      .range(-180.0, 180.0)
      .degrees()
      .help("How far the planted failure turns its match.")
      .bind(&C::local, &L::plant, &PlantedFailure::angle);
}

std::vector<Issue> cross_check(const Config& c) {
  std::vector<Issue> out;
  if (c.roi.min_height >= c.roi.max_height) {
    out.push_back({"max_height", "max_height must be greater than min_height"});
  }
  if (c.roi.range_min >= c.roi.range_max) {
    out.push_back({"range_max", "range_max must be greater than range_min"});
  }
  if (c.local.miss_probability >= c.local.hit_probability) {
    out.push_back({"miss_probability", "miss_probability must be below hit_probability"});
  }
  if (c.map.miss_probability >= c.map.hit_probability) {
    out.push_back(
        {"map_miss_probability", "map_miss_probability must be below map_hit_probability"});
  }
  return out;
}

}  // namespace

Config variant_defaults(Variant variant) {
  Config c;
  if (variant == Variant::kControlGroup) {
    c.roi.height_filter = false;
    c.roi.rings = RingSelection::kHorizontal;
    c.deskew.enabled = false;
  }
  return c;
}

std::shared_ptr<const pipeline::ParamTable<Config>> param_table(Variant variant) {
  auto t = std::make_shared<pipeline::ParamTable<Config>>(variant_defaults(variant));
  declare_cloud_stages(*t);
  declare_local_slam(*t);
  declare_global_slam(*t);
  declare_match_quality(*t);
  t->check(cross_check);
  return t;
}

}  // namespace agrimap::afpcp
