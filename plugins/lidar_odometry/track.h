// What both odometry pipelines hand their batch steps: the LiDAR pose of every sweep and the
// sweep's points kept for the map, plus the LiDAR mounting that turns them into base_link
// poses and a map cloud.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/trajectory.h"

namespace agrimap::lidar_odometry {

using XyzCloud = pcl::PointCloud<pcl::PointXYZ>;
using XyzCloudPtr = std::shared_ptr<const XyzCloud>;

// Every sweep so far: stamp [s], T_odom_lidar (odom = the LiDAR frame of the first sweep)
// and the points kept for the map (LiDAR frame).
struct Track {
  std::vector<double> stamps;
  std::vector<Eigen::Isometry3d> T_odom_lidar;
  std::vector<XyzCloudPtr> clouds;
};
using TrackPtr = std::shared_ptr<const Track>;

// T with its rotation re-orthonormalised. Isometry3d::inverse() transposes the rotation, so
// a chain of poses and motions that each inherit the last one's rounding drifts away from a
// rotation exponentially (every sweep squares the error) unless each is projected back.
Eigen::Isometry3d rigid(const Eigen::Isometry3d& T);

// `prev` (may be null) with one more sweep.
TrackPtr append(const TrackPtr& prev, double stamp, const Eigen::Isometry3d& T_odom_lidar,
                XyzCloudPtr cloud);

// The LiDAR's mounting on base_link, as agrisim's maize run has it (tf base_link <- rslidar).
struct SensorOptions {
  double height = 1.2;                                   // [m] above base_link
  double tilt = -10.0 * 3.14159265358979323846 / 180.0;  // [rad] pitch, down < 0
};
// T_base_lidar: translation (0, 0, height), rotation -tilt about +y (agrisim's convention).
Eigen::Isometry3d base_to_sensor(const SensorOptions& o);

struct TrajectoryOptions {
  SensorOptions sensor;
};
// T_map_base of every sweep; map = base_link at the first sweep.
Trajectory base_trajectory(const Track& track, const TrajectoryOptions& o);

struct MapOptions {
  SensorOptions sensor;
  double voxel_size = 0.1;  // [m] edge of the map's voxels (centroid per voxel); 0 keeps all
};
// Every sweep's kept points in the map frame, merged per voxel.
PointCloudFrame map_cloud(const Track& track, const MapOptions& o);

// Centroid per voxel of edge `leaf` [m] (hashing, no grid-size limit); leaf <= 0 copies.
XyzCloud voxel_downsample(const XyzCloud& in, double leaf);

// Finite points of `in` whose distance from the sensor lies in [range_min, range_max] [m].
XyzCloud finite_in_range(const Cloud& in, double range_min, double range_max);

// The points of `in` (LiDAR frame) at least `height` [m] above base_link through the mounting
// `sensor`: a flat-ground cut that removes the ground rings, which a tilted LiDAR draws at the
// same place in every sweep (they pull GICP towards zero motion, see the README).
XyzCloud above_ground(const XyzCloud& in, const SensorOptions& sensor, double height);
// The Log line of the ground cut: "ground cut: removed N of M points (...)", M the finite
// points in the range band it was given.
std::string ground_cut_message(std::size_t removed, std::size_t of, double height);

}  // namespace agrimap::lidar_odometry
