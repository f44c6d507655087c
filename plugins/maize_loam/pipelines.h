// The maize_loam pipeline on a labelled or plain PointCloud2 stream, wheel odometry optional:
//   ground -> stalks -> odometry -> mapping (per sweep) -> map (after the last sweep)
// Products: roi_cloud (level frame), ground (GroundPtr), ground_cloud, crop_cloud,
// ground_counts (Table 3 counts against agrisim's labels, pooled over the sweeps), seeds,
// stalk_instances, features (FeaturesPtr), lines (tracked ids), odometry_state, odometry_pose,
// map_state, pose (Pose3, T_map_base), trajectory, map_cloud, stalk_map (line samples),
// stalk_grid (OccupancyGrid).
#pragma once

#include <memory>
#include <vector>

#include "config.h"
#include "pipeline/pipeline.h"

namespace agrimap::maize {

using GroundPtr = std::shared_ptr<const GroundResult>;
using FeaturesPtr = std::shared_ptr<const std::vector<StalkFeature>>;
using OdometryStatePtr = std::shared_ptr<const OdometryState>;
using MapStatePtr = std::shared_ptr<const MapState>;

std::shared_ptr<const pipeline::PipelineDef> make_maize_loam_pipeline();

}  // namespace agrimap::maize
