// The one declaration of every parameter of the lidar_odometry plugin, bound to the option
// structs its steps read. `gicp_odometry` and `loam` share the table; each pipeline keeps only
// the parameters its steps read.
#pragma once

#include <memory>

#include "gicp.h"
#include "loam_odometry.h"
#include "pipeline/param_table.h"
#include "track.h"

namespace agrimap::lidar_odometry {

// The GICP pipeline's sweep filter.
struct FilterOptions {
  double range_min = 0.4;       // [m] the RS-LiDAR-32's minimum range
  double range_max = 100.0;     // [m]
  double voxel_size = 0.1;      // [m] centroid per voxel before matching; 0 keeps every point
  bool remove_ground = true;    // drop points below ground_height above base_link
  double ground_height = 0.15;  // [m] above base_link, through the mounting `sensor`
  SensorOptions sensor;         // the LiDAR mounting, shared with the batch steps
};

struct Config {
  FilterOptions filter;            // gicp_odometry: range band and voxel downsampling
  GicpOptions gicp;                // gicp_odometry: the registration
  FeatureOptions features;         // loam: curvature features (LOAM Sec. V-A)
  ScanToScanOptions scan_to_scan;  // loam: odometry
  MappingOptions mapping;          // loam: scan-to-map refinement
  TrajectoryOptions trajectory;    // both: LiDAR poses -> base_link trajectory
  MapOptions map;                  // both: the accumulated map cloud
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();

}  // namespace agrimap::lidar_odometry
