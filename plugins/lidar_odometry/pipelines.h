// The plugin's pipelines, both on a PointCloud2 stream (`cloud`, LiDAR frame):
//   gicp_odometry: downsample -> gicp -> trajectory, map
//   loam:          features -> scan_to_scan -> mapping -> trajectory, map
// Products: scan (XyzCloudPtr, the filtered sweep), features (LoamFeatures), gicp_state /
// odom_state / map_state (each stage's state), odom_pose (Pose3, loam's T_odom_lidar before
// mapping), pose (Pose3, T_odom_lidar of the sweep), track (TrackPtr), trajectory (Trajectory,
// T_map_base, map = base_link at the first sweep) and map (PointCloudFrame, map frame).
// `agrimap-cli run` exports trajectory (TUM, CSV, GeoJSON) and map (PCD, PLY).
#pragma once

#include <memory>

#include "pipeline/pipeline.h"

namespace agrimap::lidar_odometry {

std::shared_ptr<const pipeline::PipelineDef> make_gicp_pipeline();
std::shared_ptr<const pipeline::PipelineDef> make_loam_pipeline();

}  // namespace agrimap::lidar_odometry
