// The plugin's pipelines. `afpcp` (the paper's method) and `cartographer2d` (its control
// group) run the same steps on a PointCloud2 stream with wheel odometry:
//   roi -> deskew -> projection -> local_slam -> global_slam -> map
// and differ only in the defaults of height_filter, ring_selection and deskew.
// `cartographer2d_scan` runs local_slam -> global_slam -> map on a LaserScan stream (CARMEN,
// BreezySLAM, 2D bags), odometry optional.
#pragma once

#include <memory>

#include "config.h"
#include "local_slam.h"
#include "pipeline/pipeline.h"
#include "pose_graph.h"

namespace agrimap::afpcp {

// Products: roi_cloud, deskewed (PointCloudFrame, base frame), scan (LaserScan, base frame
// at the sweep start), local_state (LocalSlamStatePtr), pose (Pose3, T_map_base of the frame
// from local SLAM), scan_map (PointCloudFrame of the scan's returns in the map frame), submap
// (OccupancyGrid of the submap being matched), pose_graph (PoseGraphResult), trajectory
// (Trajectory, T_map_base of every frame), map (OccupancyGrid), slam_export (ExportablePtr).
using LocalSlamStatePtr = std::shared_ptr<const LocalSlamState>;

std::shared_ptr<const pipeline::PipelineDef> make_afpcp_pipeline();
std::shared_ptr<const pipeline::PipelineDef> make_cartographer2d_pipeline();
std::shared_ptr<const pipeline::PipelineDef> make_scan_pipeline();

}  // namespace agrimap::afpcp
