#include "config.h"

#include <vector>

namespace agrimap::lidar_odometry {

using pipeline::Issue;

namespace {

using C = Config;
using R = RegistrationOptions;

void declare_shared(pipeline::ParamTable<Config>& t) {
  t.param("range_min", "Minimum range")
      .range(0.0, 100.0)
      .unit("m")
      .help("Closer points (the robot, the mount, leaves brushing the sensor) are dropped.")
      .bind(&C::filter, &FilterOptions::range_min)
      .bind(&C::features, &FeatureOptions::range_min);
  t.param("range_max", "Maximum range")
      .range(0.1, 500.0)
      .unit("m")
      .help("Farther points are dropped.")
      .bind(&C::filter, &FilterOptions::range_max)
      .bind(&C::features, &FeatureOptions::range_max);
  t.param("sensor_height", "LiDAR height")
      .range(-10.0, 10.0)
      .unit("m")
      .help("LiDAR origin above base_link (agrisim maize: 1.2); turns LiDAR poses into base poses.")
      .bind(&C::filter, &FilterOptions::sensor, &SensorOptions::height)
      .bind(&C::features, &FeatureOptions::sensor, &SensorOptions::height)
      .bind(&C::trajectory, &TrajectoryOptions::sensor, &SensorOptions::height)
      .bind(&C::map, &MapOptions::sensor, &SensorOptions::height);
  t.param("sensor_tilt", "LiDAR tilt")
      .range(-90.0, 90.0)
      .degrees()
      .help("Mounting pitch of the LiDAR, down < 0 (agrisim maize: -10).")
      .bind(&C::filter, &FilterOptions::sensor, &SensorOptions::tilt)
      .bind(&C::features, &FeatureOptions::sensor, &SensorOptions::tilt)
      .bind(&C::trajectory, &TrajectoryOptions::sensor, &SensorOptions::tilt)
      .bind(&C::map, &MapOptions::sensor, &SensorOptions::tilt);
  t.param("map_voxel_size", "Map voxel size")
      .range(0.0, 5.0)
      .unit("m")
      .help("The map cloud keeps one centroid per voxel of this edge; 0 keeps every point.")
      .bind(&C::map, &MapOptions::voxel_size);
}

void declare_gicp(pipeline::ParamTable<Config>& t) {
  t.param("voxel_size", "Voxel size")
      .range(0.0, 2.0)
      .unit("m")
      .help("Sweeps are merged per voxel (centroid) before GICP; 0 keeps every point.")
      .bind(&C::filter, &FilterOptions::voxel_size);
  t.param("remove_ground", "Remove ground")
      .help(
          "Drop points lower than ground_height above base_link before registration. The ground "
          "rings "
          "of a tilted LiDAR lie at the same place in every sweep and pull GICP towards zero "
          "motion (agrisim maize: 72 % of the true motion with them, 96 % without).")
      .bind(&C::filter, &FilterOptions::remove_ground)
      .bind(&C::features, &FeatureOptions::remove_ground);
  t.param("ground_height", "Ground height")
      .range(-10.0, 10.0)
      .unit("m")
      .help("With remove_ground: points below this height above base_link (flat ground) go.")
      .bind(&C::filter, &FilterOptions::ground_height)
      .bind(&C::features, &FeatureOptions::ground_height);
  t.param("solver", "GICP solver")
      .choices({"pcl", "own"})  // GicpSolver's order
      .help(
          "'pcl': PCL's GeneralizedIterativeClosestPoint, the reference; 'own': the same cost "
          "with covariances kept per sweep, TBB-parallel and Gauss-Newton on SE(3), faster.")
      .bind(&C::gicp, &GicpOptions::solver);
  t.param("max_correspondence_distance", "Max correspondence distance")
      .range(0.01, 10.0)
      .unit("m")
      .help("Point pairs farther apart after the current estimate are ignored.")
      .bind(&C::gicp, &GicpOptions::max_correspondence_distance);
  t.param("max_iterations", "Max iterations")
      .range(1, 500)
      .help("GICP iterations (correspondences renewed each time).")
      .bind(&C::gicp, &GicpOptions::max_iterations);
  t.param("transformation_epsilon", "Transformation epsilon")
      .range(1e-9, 1.0)
      .unit("m, rad")
      .help("GICP stops when an update is smaller.")
      .bind(&C::gicp, &GicpOptions::transformation_epsilon);
  t.param("covariance_neighbours", "Covariance neighbours")
      .range(5, 100)
      .help("Nearest points per point covariance (Segal et al.: 20).")
      .bind(&C::gicp, &GicpOptions::covariance_neighbours);
  t.param("min_points", "Minimum points")
      .range(3, 100000)
      .help("A sweep with fewer usable points (or correspondences) keeps the motion prior.")
      .bind(&C::gicp, &GicpOptions::min_points);
}

void declare_loam(pipeline::ParamTable<Config>& t) {
  using F = FeatureOptions;
  t.param("curvature_neighbours", "Curvature neighbours")
      .range(1, 20)
      .help("Points on each side along the ring for the smoothness (LOAM eq. 1; A-LOAM: 5).")
      .bind(&C::features, &F::neighbours);
  t.param("sectors", "Sectors per ring")
      .range(1, 36)
      .help("Each sector of a ring picks its own edges and planes (A-LOAM: 6).")
      .bind(&C::features, &F::sectors);
  t.param("sharp_per_sector", "Edges per sector")
      .range(0, 100)
      .help("Sharpest points per sector matched by the odometry (A-LOAM: 2).")
      .bind(&C::features, &F::sharp_per_sector);
  t.param("less_sharp_per_sector", "Less-sharp per sector")
      .range(0, 1000)
      .help("Edge points per sector kept for the next sweep and the map (A-LOAM: 20).")
      .bind(&C::features, &F::less_sharp_per_sector);
  t.param("flat_per_sector", "Planes per sector")
      .range(0, 100)
      .help("Smoothest points per sector matched by the odometry (A-LOAM: 4).")
      .bind(&C::features, &F::flat_per_sector);
  t.param("edge_threshold", "Edge curvature")
      .range(0.0, 100.0)
      .unit("m^2")
      .help("Smoothness above which a point can be an edge (A-LOAM: 0.1).")
      .bind(&C::features, &F::edge_threshold);
  t.param("plane_threshold", "Plane curvature")
      .range(0.0, 100.0)
      .unit("m^2")
      .help("Smoothness below which a point can be planar (A-LOAM: 0.1).")
      .bind(&C::features, &F::plane_threshold);
  t.param("less_flat_voxel", "Less-flat voxel")
      .range(0.0, 2.0)
      .unit("m")
      .help("Voxel of the less-flat points kept for the next sweep and the map (A-LOAM: 0.2).")
      .bind(&C::features, &F::less_flat_voxel);
  t.param("odometry_iterations", "Odometry iterations")
      .range(1, 100)
      .help("Ceres iterations per correspondence round of scan-to-scan matching (A-LOAM: 4).")
      .bind(&C::scan_to_scan, &ScanToScanOptions::registration, &R::iterations);
  t.param("correspondence_distance", "Correspondence distance")
      .range(0.01, 10.0)
      .unit("m")
      .help("Farthest of the 5 neighbours that make a line or plane correspondence (A-LOAM: 1).")
      .bind(&C::scan_to_scan, &ScanToScanOptions::registration, &R::max_distance)
      .bind(&C::mapping, &MappingOptions::registration, &R::max_distance);
  t.param("huber_scale", "Huber scale")
      .range(0.001, 10.0)
      .unit("m")
      .help("Scale of the Huber loss of both registrations (A-LOAM: 0.1).")
      .bind(&C::scan_to_scan, &ScanToScanOptions::registration, &R::huber)
      .bind(&C::mapping, &MappingOptions::registration, &R::huber);
  t.param("mapping_every", "Mapping interval")
      .range(1, 100)
      .help("Scan-to-map refinement every n-th sweep; between them the odometry is corrected.")
      .bind(&C::mapping, &MappingOptions::every);
  t.param("mapping_window", "Local map sweeps")
      .range(1, 1000)
      .help("Mapped sweeps whose features make the local map.")
      .bind(&C::mapping, &MappingOptions::window);
  t.param("mapping_iterations", "Mapping iterations")
      .range(1, 100)
      .help("Ceres iterations per correspondence round of scan-to-map matching (A-LOAM: 10).")
      .bind(&C::mapping, &MappingOptions::registration, &R::iterations);
  t.param("map_edge_voxel", "Local map edge voxel")
      .range(0.0, 2.0)
      .unit("m")
      .help("Voxel of the local map's edge points (A-LOAM: 0.4; 0.2 for thin stalks).")
      .bind(&C::mapping, &MappingOptions::edge_voxel);
  t.param("map_plane_voxel", "Local map plane voxel")
      .range(0.0, 2.0)
      .unit("m")
      .help("Voxel of the local map's planar points (A-LOAM: 0.8).")
      .bind(&C::mapping, &MappingOptions::plane_voxel);
}

std::vector<Issue> cross_check(const Config& c) {
  std::vector<Issue> out;
  if (c.filter.range_min >= c.filter.range_max) {
    out.push_back({"range_max", "range_max must be greater than range_min"});
  }
  return out;
}

}  // namespace

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  auto t = std::make_shared<pipeline::ParamTable<Config>>(Config{});
  declare_shared(*t);
  declare_gicp(*t);
  declare_loam(*t);
  t->check(cross_check);
  return t;
}

}  // namespace agrimap::lidar_odometry
