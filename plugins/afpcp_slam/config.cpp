#include "config.h"

#include <vector>

namespace agrimap::afpcp {

using pipeline::Issue;
using pipeline::ParamSpec;

std::shared_ptr<const pipeline::ParamTable<Config>> param_table(Variant variant) {
  const bool afpcp = variant == Variant::kAfpcp;
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  auto spec = [](const char* key, const char* label, double lo, double hi, const char* unit,
                 const char* help, std::vector<std::string> steps) {
    return ParamSpec{key, label, {}, {}, lo, hi, unit, help, {}, std::move(steps)};
  };
  auto flag = [](const char* key, const char* label, const char* help,
                 std::vector<std::string> steps) {
    return ParamSpec{key, label, {}, {}, {}, {}, "", help, {}, std::move(steps)};
  };
  const std::vector<std::string> roi{"roi"}, dsk{"deskew"}, proj{"projection"};
  const std::vector<std::string> local{"local_slam"}, global{"global_slam"}, map{"map"};

  t->add_double(
      spec("sensor_height", "Sensor height", 0.0, 5.0, "m",
           "LiDAR origin above base_link (the floor); heights are measured from there.", {"roi"}),
      &Config::sensor_height, 0.75);
  t->add_bool(flag("height_filter", "Height band",
                   "Keep only points between min_height and max_height (AF-PCP); the control "
                   "group keeps every height.",
                   roi),
              &Config::height_filter, afpcp);
  t->add_double(spec("min_height", "Minimum height", -5.0, 10.0, "m",
                     "Lowest point kept, above the floor (paper: 0.5).", roi),
                &Config::min_height, 0.5);
  t->add_double(spec("max_height", "Maximum height", -5.0, 10.0, "m",
                     "Highest point kept, above the floor (paper: 1.5).", roi),
                &Config::max_height, 1.5);
  t->add_double(
      spec("range_min", "Minimum range", 0.0, 100.0, "m",
           "Closer points (horizontal range from the sensor) are dropped.", {"roi", "local_slam"}),
      &Config::range_min, 0.2);
  t->add_double(
      spec("range_max", "Maximum range", 0.1, 200.0, "m",
           "Farther points (horizontal range from the sensor) are dropped.", {"roi", "local_slam"}),
      &Config::range_max, 15.0);
  t->add_enum({"ring_selection",
               "Rings",
               {},
               {},
               {},
               {},
               "",
               "'all' rings (AF-PCP) or only the ring nearest 0 deg elevation, what a 2D laser "
               "at sensor height sees (control group).",
               {},
               roi},
              &Config::ring_selection, afpcp ? "all" : "horizontal", {"all", "horizontal"});
  t->add_bool(flag("deskew", "Motion deskew",
                   "Move every point into the base frame at the sweep start with linearly "
                   "interpolated wheel odometry (formulas 5-6b).",
                   dsk),
              &Config::deskew, afpcp);
  t->add_double(spec("scan_time", "Scan time", 0.001, 1.0, "s",
                     "Duration of one sweep (paper: 0.1); odometry must cover it.", dsk),
                &Config::scan_time, 0.1);
  t->add_int(spec("angular_bins", "Angular bins", 90, 14400, "",
                  "Bins of the vertical projection over 360 deg (formula 4, paper: 1800).", proj),
             &Config::angular_bins, 1800);

  t->add_double(spec("resolution", "Submap resolution", 0.01, 1.0, "m",
                     "Cell size of the local submaps.", local),
                &Config::resolution, 0.05);
  t->add_double(
      spec("voxel_size", "Scan voxel size", 0.0, 1.0, "m",
           "Scan points are merged per voxel before matching and insertion; 0 keeps all.", local),
      &Config::voxel_size, 0.025);
  t->add_double(spec("hit_probability", "Hit probability", 0.5, 0.99, "",
                     "Occupancy a hit gives an unknown cell (odds multiply on later hits).", local),
                &Config::hit_probability, 0.55);
  t->add_double(
      spec("miss_probability", "Miss probability", 0.01, 0.5, "",
           "Occupancy a miss gives an unknown cell (odds multiply on later misses).", local),
      &Config::miss_probability, 0.49);
  t->add_int(spec("scans_per_submap", "Scans per submap", 1, 10000, "",
                  "Insertions into a submap before the next one starts; two are active.", local),
             &Config::scans_per_submap, 35);
  t->add_double(spec("missing_data_ray_length", "Missing-data ray", 0.0, 100.0, "m",
                     "Free-space ray inserted for a beam without a return; 0 inserts none.", local),
                &Config::missing_data_ray_length, 5.0);
  t->add_bool(flag("use_odometry", "Odometry prior",
                   "Predict each pose with the odometry motion since the previous frame.", local),
              &Config::use_odometry, true);
  t->add_bool(flag("online_correlative", "Real-time correlative matching",
                   "Search a window around the prediction before the Ceres refinement.", local),
              &Config::online_correlative, true);
  t->add_bool(flag("csm_branch_and_bound", "Branch-and-bound window search",
                   "Search the correlative window exactly by branch and bound on precomputed "
                   "max grids (for wide windows, e.g. scan-only logs); the match, not the "
                   "prediction, then anchors the Ceres translation term.",
                   local),
              &Config::csm_branch_and_bound, false);
  t->add_enum({"match_score",
               "Match score",
               {},
               {},
               {},
               {},
               "",
               "What the scan matchers score a point by: the cell's 'probability' "
               "(Cartographer), or a 'likelihood' field of the distance to the nearest "
               "occupied cell (Olson), for logs that keep only a scan every 0.5-1 m.",
               {},
               local},
              &Config::match_score, "probability", {"probability", "likelihood"});
  t->add_double(spec("likelihood_sigma", "Likelihood sigma", 0.001, 1.0, "m",
                     "Standard deviation of the likelihood field around occupied cells. About "
                     "the gap between neighbouring beams 9 m away (0.15 m for 1 deg beams, "
                     "0.075 m for 0.5 deg): a wall seen at a glancing angle is a row of "
                     "isolated hits, and a narrower field leaves the gaps scoring nothing.",
                     local),
                &Config::likelihood_sigma, 0.05);
  t->add_double(spec("likelihood_unknown", "Likelihood unknown score", 0.0, 1.0, "",
                     "Score of a point in space the submap has not seen as free (free space "
                     "scores 0): keeps scans from being pulled back into the mapped area.",
                     local),
                &Config::likelihood_unknown, 0.3);
  t->add_double(spec("csm_conflict_share", "Beam conflict share", 0.0, 1.0, "",
                     "With branch and bound: when more than this share of a matched scan's "
                     "beams would pass through walls of the submap, search for other poses and "
                     "keep the one with the best score times free share; 1 turns it off.",
                     local),
                &Config::csm_conflict_share, 0.4);
  t->add_int(spec("csm_conflict_alternatives", "Conflict alternatives", 0, 8, "",
                  "How many other poses that search tries (each outside 0.3 m / 10 deg of the "
                  "ones before).",
                  local),
             &Config::csm_conflict_alternatives, 2);
  t->add_double(spec("csm_linear_window", "CSM linear window", 0.0, 5.0, "m",
                     "Half size of the correlative search in x and y.", local),
                &Config::csm_linear_window, 0.1);
  t->add_double(spec("csm_angular_window", "CSM angular window", 0.0, 180.0, "deg",
                     "Half size of the correlative search in yaw.", local),
                &Config::csm_angular_window, 20.0);
  t->add_double(spec("csm_translation_cost", "CSM translation cost", 0.0, 100.0, "1/m",
                     "Score penalty per metre away from the prediction.", local),
                &Config::csm_translation_cost, 0.1);
  t->add_double(spec("csm_rotation_cost", "CSM rotation cost", 0.0, 100.0, "1/rad",
                     "Score penalty per radian away from the prediction.", local),
                &Config::csm_rotation_cost, 0.1);
  t->add_double(spec("ceres_occupied_weight", "Occupied-space weight", 0.0, 1e6, "",
                     "Weight of the occupied-space cost (bicubic grid).", local),
                &Config::ceres_occupied_weight, 1.0);
  t->add_double(spec("ceres_translation_weight", "Translation weight", 0.0, 1e6, "",
                     "Weight pulling x, y towards the odometry prediction.", local),
                &Config::ceres_translation_weight, 10.0);
  t->add_double(spec("ceres_rotation_weight", "Rotation weight", 0.0, 1e6, "",
                     "Weight pulling yaw towards the correlative result.", local),
                &Config::ceres_rotation_weight, 40.0);
  t->add_int(spec("ceres_iterations", "Ceres iterations", 1, 1000, "",
                  "Maximum iterations of the Ceres scan matcher.", local),
             &Config::ceres_iterations, 20);
  t->add_double(
      spec("motion_filter_distance", "Motion filter distance", 0.0, 100.0, "m",
           "A scan is inserted when the robot moved farther since the last insertion.", local),
      &Config::motion_filter_distance, 0.2);
  t->add_double(
      spec("motion_filter_angle", "Motion filter angle", 0.0, 180.0, "deg",
           "A scan is inserted when the robot turned more since the last insertion.", local),
      &Config::motion_filter_angle, 1.0);
  t->add_double(
      spec("motion_filter_time", "Motion filter time", 0.0, 3600.0, "s",
           "A scan is inserted when this long has passed since the last insertion.", local),
      &Config::motion_filter_time, 5.0);

  t->add_bool(
      flag("loop_closure", "Loop closure",
           "Search loop closures by branch and bound; off only assembles local SLAM.", global),
      &Config::loop_closure, true);
  t->add_double(spec("loop_min_score", "Loop minimum score", 0.0, 1.0, "",
                     "Mean probability of the matched points a loop closure needs.", global),
                &Config::loop_min_score, 0.55);
  t->add_double(spec("loop_linear_window", "Loop linear window", 0.0, 50.0, "m",
                     "Half size of the loop-closure search in x and y.", global),
                &Config::loop_linear_window, 2.0);
  t->add_double(spec("loop_angular_window", "Loop angular window", 0.0, 180.0, "deg",
                     "Half size of the loop-closure search in yaw.", global),
                &Config::loop_angular_window, 20.0);
  t->add_double(spec("loop_max_distance", "Loop search distance", 0.0, 1000.0, "m",
                     "Submaps whose origin is farther from the node are not searched.", global),
                &Config::loop_max_distance, 8.0);
  t->add_int(spec("loop_branch_depth", "Branch-and-bound depth", 1, 12, "",
                  "Levels of the precomputed max grids.", global),
             &Config::loop_branch_depth, 7);
  t->add_int(spec("loop_node_stride", "Loop node stride", 1, 1000, "",
                  "Only every n-th node is matched against finished submaps.", global),
             &Config::loop_node_stride, 3);
  t->add_int(spec("loop_rounds", "Loop search rounds", 1, 20, "",
                  "Search, optimise, and search again from the optimised poses, until a round "
                  "finds nothing new or this many rounds ran.",
                  global),
             &Config::loop_rounds, 1);
  t->add_double(spec("constraint_translation_weight", "Constraint translation weight", 0.0, 1e6,
                     "1/m", "Square root information of constraint translations.", global),
                &Config::constraint_translation_weight, 100.0);
  t->add_double(spec("constraint_rotation_weight", "Constraint rotation weight", 0.0, 1e6, "1/rad",
                     "Square root information of constraint rotations.", global),
                &Config::constraint_rotation_weight, 100.0);
  t->add_double(spec("loop_huber_scale", "Huber scale", 0.0, 1e6, "",
                     "Scale of the Huber loss on loop-closure residuals.", global),
                &Config::loop_huber_scale, 1.0);
  t->add_int(spec("optimization_iterations", "Optimisation iterations", 1, 1000, "",
                  "Ceres iterations of the sparse pose adjustment.", global),
             &Config::optimization_iterations, 50);
  t->add_double(spec("map_resolution", "Map resolution", 0.01, 1.0, "m",
                     "Cell size of the final occupancy grid.", map),
                &Config::map_resolution, 0.05);
  // The submaps' 0.55 / 0.49 suit matching, but a cell needs ~34 misses to fall below Nav2's
  // free threshold (0.196) at 0.49, more than the motion filter gives an aisle: the exported
  // map would be grey. The final map therefore has its own, stronger update model.
  t->add_double(spec("map_hit_probability", "Map hit probability", 0.5, 0.99, "",
                     "Occupancy a hit gives an unknown cell of the final map (one hit makes it "
                     "occupied under Nav2's 0.65).",
                     map),
                &Config::map_hit_probability, 0.7);
  t->add_double(spec("map_miss_probability", "Map miss probability", 0.01, 0.5, "",
                     "Occupancy a miss gives an unknown cell of the final map (four misses make "
                     "it free under Nav2's 0.196).",
                     map),
                &Config::map_miss_probability, 0.4);

  t->check([](const Config& c) {
    std::vector<Issue> out;
    if (c.min_height >= c.max_height) {
      out.push_back({"max_height", "max_height must be greater than min_height"});
    }
    if (c.range_min >= c.range_max) {
      out.push_back({"range_max", "range_max must be greater than range_min"});
    }
    if (c.miss_probability >= c.hit_probability) {
      out.push_back({"miss_probability", "miss_probability must be below hit_probability"});
    }
    if (c.map_miss_probability >= c.map_hit_probability) {
      out.push_back(
          {"map_miss_probability", "map_miss_probability must be below map_hit_probability"});
    }
    return out;
  });
  return t;
}

}  // namespace agrimap::afpcp
