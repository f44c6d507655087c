#include "config.h"

namespace agrimap::maize {

namespace {

using C = Config;
using G = GroundOptions;
using S = StalkOptions;

void declare_ground(pipeline::ParamTable<Config>& t) {
  t.param("ground_mode", "Ground filter")
      .choices({"piecewise", "ransac", "iqr_ransac", "iqr_lsq"})  // GroundMode's order
      .help(
          "'piecewise' (the paper) or one plane over the ROI by Table 3's baselines: plain "
          "RANSAC, IQR gate + RANSAC, IQR gate + least squares.")
      .bind(&C::ground, &G::mode);
  t.param("roi_ahead", "ROI ahead")
      .range(1.0, 50.0)
      .unit("m")
      .help("Far end of the pass-through ROI ahead of the LiDAR (paper: 10).")
      .bind(&C::ground, &G::x_max);
  t.param("roi_behind", "ROI behind")
      .range(0.0, 50.0)
      .unit("m")
      .help(
          "Near end of the ROI behind the LiDAR (paper: 0, the ROI starts at the LiDAR). 10 "
          "here, the whole ring: past the row end the paper's ROI holds no stalk, odometry "
          "kept the wheel prior through the turn and the heading error it took stayed (48 "
          "days, seed 2, with max_row_angle and max_turn: end-point error 5.82 -> 1.62 % "
          "over 34 m, docs/benchmarks/maize.md). The RS-LiDAR-32 sees 360 deg; behind, the "
          "tilted beams meet the seed slice from 3.5 m on.")
      .bind(&C::ground, &G::x_behind);
  t.param("deskew", "Deskew")
      .help(
          "Move each point to where it would have been seen at the sweep's stamp, by its "
          "time field and the wheel odometry's last motion (constant velocity; off without "
          "odometry or time). A turning sweep (9.5 deg per 0.1 s in a headland turn) smears a "
          "stalk 5 m away by ~0.8 m otherwise. Off: on agrisim maize (seed 2) it made the "
          "end-point error worse at 48 and 95 days (1.62 -> 2.14 %, 8.20 -> 14.16 %) and did "
          "not let the turn's sweeps be registered (docs/benchmarks/maize.md).")
      .bind(&C::ground, &G::deskew);
  t.param("roi_half_width", "ROI half width")
      .range(0.5, 50.0)
      .unit("m")
      .help("Half width of the ROI across (paper: 5).")
      .bind(&C::ground, &G::y_half);
  t.param("sensor_height", "Sensor height")
      .range(0.1, 5.0)
      .unit("m")
      .help("LiDAR above the ground under the robot, h of formulas 1-2 (paper: 1.2).")
      .bind(&C::ground, &G::sensor_height)
      .bind(&C::odometry, &OdometryOptions::sensor_height)
      .bind(&C::mapping, &MappingOptions::sensor_height)
      .bind(&C::exports, &ExportOptions::sensor_height);
  t.param("tilt", "LiDAR tilt")
      .range(-45.0, 45.0)
      .degrees()
      .help("Mount pitch alpha_L, down < 0 (paper: 0 to -15; agrisim's default -10).")
      .bind(&C::ground, &G::tilt);
  t.param("lowest_beam", "Lowest beam")
      .range(-60.0, 0.0)
      .degrees()
      .help("Elevation alpha_b of the lowest ring (RS-LiDAR-32: -25).")
      .bind(&C::ground, &G::lowest_beam);
  t.param("beam_step", "Vertical resolution")
      .range(0.05, 10.0)
      .degrees()
      .help("Delta alpha between rings (40 deg over 31 gaps for the 32 rings).")
      .bind(&C::ground, &G::beam_step);
  t.param("rings_per_slice", "Rings per slice")
      .range(1, 32)
      .help(
          "eta of formula 2; not in the paper. 3 gives 7-8 slices within 10 m at 1.2 m and "
          "-10 deg, each with >1000 ground points: fewer rings let a slice under dense maize "
          "hold too few ground points for a plane.")
      .bind(&C::ground, &G::rings_per_slice);
  t.param("iqr_coefficient", "IQR coefficient")
      .range(0.0, 5.0)
      .help("Gate [Q1 - k IQR, Q3 + k IQR] of z per slice (paper: 0.5).")
      .bind(&C::ground, &G::iqr_coefficient);
  t.param("ground_ransac_threshold", "Plane RANSAC threshold")
      .range(0.001, 1.0)
      .unit("m")
      .help(
          "Inlier distance of the plane RANSAC; not in the paper: 2 sigma of the LiDAR's 2 cm "
          "range noise.")
      .bind(&C::ground, &G::ransac_threshold);
  t.param("ground_ransac_iterations", "Plane RANSAC iterations")
      .range(1, 10000)
      .help(
          "Samples per plane; not in the paper: 60 find a plane holding >= 40 % of the gated "
          "points with probability > 0.98.")
      .bind(&C::ground, &G::ransac_iterations);
  t.param("max_normal_angle", "Validation angle")
      .range(0.0, 90.0)
      .degrees()
      .help("Largest normal change between neighbouring slices (paper: 15).")
      .bind(&C::ground, &G::max_normal_angle);
  t.param("max_plane_offset", "Validation offset")
      .range(0.0, 1.0)
      .unit("m")
      .help("Largest height step between neighbouring slices where they meet (paper: 0.05).")
      .bind(&C::ground, &G::max_offset);
  t.param("ground_distance", "Ground distance")
      .range(0.0, 1.0)
      .unit("m")
      .help(
          "Points lower than this over their slice plane are ground; not in the paper: 2.5 "
          "sigma of the range noise, so few ground points stay while a stalk loses 5 cm.")
      .bind(&C::ground, &G::ground_distance);
}

void declare_stalks(pipeline::ParamTable<Config>& t) {
  t.param("seed_height", "Seed slice height")
      .range(0.0, 3.0)
      .unit("m")
      .help("Centre of the seed slice above the local ground (paper: 0.27).")
      .bind(&C::stalks, &S::seed_height);
  t.param("seed_thickness", "Seed slice thickness")
      .range(0.01, 1.0)
      .unit("m")
      .help(
          "Thickness of the seed slice (paper: 0.05). 0.15 here: the paper's RS-LiDAR-32 "
          "packs its rings near the horizon, agrisim's spreads 32 rings evenly 1.29 deg apart, "
          "so 5 cm holds 0-1 ring of a stalk 3 m away (7 cm between rings) and no cluster.")
      .bind(&C::stalks, &S::seed_thickness);
  t.param("dbscan_eps", "DBSCAN eps")
      .range(0.01, 1.0)
      .unit("m")
      .help("DBSCAN neighbourhood radius R_eps (paper: 0.1).")
      .bind(&C::stalks, &S::eps);
  t.param("dbscan_min_points", "DBSCAN MinPts")
      .range(1, 100)
      .help(
          "DBSCAN core-point count R_MinPts, the point itself included (paper: 5). 3 here: a "
          "2 cm stalk 3 m away returns 2-3 points per ring at 0.2 deg azimuth steps.")
      .bind(&C::stalks, &S::min_points);
  t.param("max_seed_width", "Seed width limit")
      .range(0.01, 2.0)
      .unit("m")
      .help(
          "A seed cluster wider than this is leaves or several plants; not in the paper: "
          "twice a stalk's diameter plus the 2 cm noise on both sides.")
      .bind(&C::stalks, &S::max_seed_width);
  t.param("check_rows", "Planting-line check")
      .help("Keep only seed clusters near planting lines at the row spacing (paper).")
      .bind(&C::stalks, &S::check_rows);
  t.param("row_spacing", "Row spacing")
      .range(0.1, 5.0)
      .unit("m")
      .help("Distance between planting lines, known from sowing (agrisim: 0.6).")
      .bind(&C::stalks, &S::row_spacing);
  t.param("row_tolerance", "Row tolerance")
      .range(0.0, 2.0)
      .unit("m")
      .help(
          "Largest distance of a stalk from its planting line; not in the paper: four times "
          "agrisim's 3 cm plant jitter.")
      .bind(&C::stalks, &S::row_tolerance);
  t.param("max_row_angle", "Row direction search")
      .range(0.0, 90.0)
      .degrees()
      .help(
          "The planting-line check searches the rows' direction within this angle of the "
          "LiDAR's x axis (paper: 0, rows straight ahead). 90 here: in a headland turn the "
          "rows run at any angle through the LiDAR frame, and the check along x alone "
          "rejects most stalks in view (a field turned by 37 deg: under 60 of 100 kept).")
      .bind(&C::stalks, &S::max_row_angle);
  t.param("growth", "Region growing")
      .choices({"box", "median_direction"})  // GrowMethod's order
      .help("The paper's box method (fast) or Jin et al.'s median direction (more accurate).")
      .bind(&C::stalks, &S::grow);
  t.param("box_size", "Growing box size")
      .range(0.01, 1.0)
      .unit("m")
      .help("Footprint of the box method's slice (paper: 0.10 x 0.10).")
      .bind(&C::stalks, &S::box_size);
  t.param("box_height", "Growing box height")
      .range(0.01, 1.0)
      .unit("m")
      .help("Thickness of the box method's slice (paper: 0.05).")
      .bind(&C::stalks, &S::box_height);
  t.param("growth_radius", "Growth radius")
      .range(0.01, 1.0)
      .unit("m")
      .help("R_d of the median-direction method (paper: 0.05).")
      .bind(&C::stalks, &S::growth_radius);
  t.param("max_stalk_height", "Growth height limit")
      .range(0.1, 5.0)
      .unit("m")
      .help(
          "Growing upwards stops this high over the ground; not in the paper: above 1 m "
          "leaves of 60-95 day maize hide the stalk.")
      .bind(&C::stalks, &S::max_height);
  t.param("max_gap", "Growth gap")
      .range(0, 20)
      .help(
          "Empty growing steps crossed before growing stops; not in the paper, whose 5 cm "
          "steps assume rings closer than 5 cm: agrisim's are 7 cm apart at 3 m.")
      .bind(&C::stalks, &S::max_gap);
  t.param("min_stalk_points", "Stalk points")
      .range(2, 1000)
      .help(
          "Fewest line inliers of a stalk; not in the paper: two rings of two returns each "
          "plus the seeds.")
      .bind(&C::stalks, &S::min_stalk_points);
  t.param("line_threshold", "Line RANSAC threshold")
      .range(0.001, 1.0)
      .unit("m")
      .help(
          "Inlier distance of the stalk line; not in the paper: stalk radius (~1 cm) plus the "
          "2 cm range noise, so leaf points 5 cm out are outliers.")
      .bind(&C::stalks, &S::line_threshold);
  t.param("vertical_lines", "Vertical stalk lines")
      .help(
          "The RANSAC line selects the stalk's points; the landmark is then the vertical line "
          "through their mean. Not in the paper: from 2-3 rings 7 cm apart with 2 cm noise the "
          "fitted direction is off by up to 15 deg, and a tilted reference line drags the "
          "pose's pitch and roll; maize stalks stand within a few degrees of vertical.")
      .bind(&C::stalks, &S::vertical_lines);
  t.param("max_line_tilt", "Stalk tilt limit")
      .range(0.0, 90.0)
      .degrees()
      .help("Lines farther than this from vertical are no stalk (a leaf blade); not in the paper.")
      .bind(&C::stalks, &S::max_line_tilt);
}

void declare_odometry(pipeline::ParamTable<Config>& t) {
  using O = OdometryOptions;
  using M = MappingOptions;
  t.param("association_gate", "Association gate")
      .range(0.0, 2.0)
      .unit("m")
      .help(
          "A stalk point votes for the nearest line within this distance; not in the paper: "
          "less than half the 0.25 m plant spacing, so a neighbour is never nearer.")
      .bind(&C::odometry, &O::association, &AssociationOptions::gate)
      .bind(&C::mapping, &M::association, &AssociationOptions::gate);
  t.param("vote_share", "Vote share")
      .range(0.0, 1.0)
      .help("Share of a stalk's points that must vote for one line to associate them.")
      .bind(&C::odometry, &O::association, &AssociationOptions::min_vote_share)
      .bind(&C::mapping, &M::association, &AssociationOptions::min_vote_share);
  t.param("huber", "Huber scale")
      .range(0.001, 10.0)
      .unit("m")
      .help(
          "Huber loss scale of the residuals; not in the paper: past 5 cm a point is a leaf "
          "or a wrong match more often than noise.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::huber)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::huber);
  t.param("lm_iterations", "LM iterations")
      .range(1, 200)
      .help("Levenberg-Marquardt iterations per registration.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::max_iterations)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::max_iterations);
  t.param("ground_weight", "Ground weight")
      .range(0.0, 100.0)
      .help(
          "Weight of the ground point-to-plane term; not in the paper, which leaves z, roll "
          "and pitch to vertical stalk lines that cannot fix them.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::ground_weight)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::ground_weight);
  t.param("tilt_weight", "Tilt prior weight")
      .range(0.0, 1e4)
      .unit("1/rad")
      .help(
          "Weight of the roll and pitch change from the motion prior; not in the paper. "
          "Between tall rows the ground is seen only along the lane, which leaves the roll to "
          "the stalks; at 60 days it drifted 40 deg in 6 s without this. 50: 1 deg costs "
          "about as much as 10 stalk points 3 cm off their lines.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::tilt_weight)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::tilt_weight);
  t.param("max_turn", "Turn limit")
      .range(0.0, 180.0)
      .degrees()
      .help(
          "A sweep turning more than this (by the motion prior) keeps the prior in odometry "
          "and mapping; 0 never; not in the paper. 3 here: in agrisim's 0.3 m headland turn "
          "the robot turns 9.5 deg per 0.1 s sweep, which skews a stalk 5 m away by up to "
          "0.8 m (no deskew); registering those sweeps left -5.7 deg of heading error after "
          "the turn (48 days, seed 1), the wheels' yaw over the 2 s of the turn -0.4 deg. "
          "Along a lane the robot turns < 0.5 deg per sweep.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::max_turn)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::max_turn);
  t.param("min_matches", "Matched stalks")
      .range(1, 100)
      .help(
          "Fewer associated stalks (headland turns) keep the motion prior: two lines fix x, "
          "y and yaw, a third guards against one wrong match.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::min_matches)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::min_matches);
  t.param("max_correction", "Correction limit")
      .range(0.0, 10.0)
      .unit("m")
      .help(
          "A registration moving the pose farther than this from the prior is refused: the "
          "robot moves 5 cm per sweep at 0.5 m/s and 10 Hz.")
      .bind(&C::odometry, &O::registration, &RegistrationOptions::max_correction)
      .bind(&C::mapping, &M::registration, &RegistrationOptions::max_correction);
  t.param("odometry_window", "Odometry window")
      .range(1, 100)
      .help(
          "Sweeps a stalk stays matchable for odometry after it was last segmented; not in "
          "the paper (previous sweep only): with 1.29 deg rings a stalk is segmented in about "
          "one sweep of four, 5 sweeps are 25 cm of travel.")
      .bind(&C::odometry, &O::window);
  t.param("map_every", "Mapping interval")
      .range(1, 100)
      .help("Sweeps between registrations against the stalk-line map (paper: 4).")
      .bind(&C::mapping, &M::every);
  t.param("map_radius", "Map radius")
      .range(1.0, 100.0)
      .unit("m")
      .help("Map stalks nearer than this to the LiDAR are matched; a little beyond the ROI.")
      .bind(&C::mapping, &M::map_radius);
  t.param("map_voxel", "Map voxel")
      .range(0.005, 1.0)
      .unit("m")
      .help("Voxel size of the map cloud.")
      .bind(&C::mapping, &M::voxel);
  t.param("grid_resolution", "Stalk grid resolution")
      .range(0.01, 1.0)
      .unit("m")
      .help("Cell size of the stalk occupancy grid.")
      .bind(&C::exports, &ExportOptions::grid_resolution);
  t.param("min_hits", "Stalk confirmations")
      .range(1, 100)
      .help("Map registrations a stalk needs to be exported (a candidate seen once is not).")
      .bind(&C::exports, &ExportOptions::min_hits);
}

}  // namespace

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  static const auto table = [] {
    auto t = std::make_shared<pipeline::ParamTable<Config>>();
    declare_ground(*t);
    declare_stalks(*t);
    declare_odometry(*t);
    return t;
  }();
  return table;
}

}  // namespace agrimap::maize
