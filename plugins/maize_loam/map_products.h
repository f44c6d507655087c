// The products of the map step: line samples of tracked stalks and of the stalk-line map, the
// map cloud, the stalk occupancy grid and the plant map (GeoJSON points + LAS map cloud).
#pragma once

#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/occupancy_grid.h"
#include "pipeline/exportable.h"
#include "tracker.h"

namespace agrimap::maize {

// Points every 2 cm along each stalk's inlier extent, instances = its tracked id.
PointCloudFrame line_samples(const std::vector<StalkFeature>& stalks, double stamp,
                             const std::string& frame);
// The map's voxelised non-ground points in the map frame.
PointCloudFrame map_cloud(const MapState& map, double stamp);
// Points along each landmark with >= min_hits sweeps, instances = landmark index + 1.
PointCloudFrame landmark_samples(const MapState& map, int min_hits, double stamp);
// 100 in the cells of confirmed stalk feet, 0 elsewhere in their bounding box (+1 m).
OccupancyGrid stalk_grid(const MapState& map, int min_hits, double resolution, double stamp);
// stalks.geojson (a Point per confirmed stalk: id, hits, height [m]) and map_cloud.las.
pipeline::ExportablePtr plant_map(const MapState& map, int min_hits);

}  // namespace agrimap::maize
