// Lanes (paper Sec. 2.5): Boost's Dijkstra on the topological graph between the ends of the
// lanes between detected rows, or between given start / goal points; and the files of the
// graph and the lanes in the cloud's CRS (Nav2 route GeoJSON with a `crs` member, CSV).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/exportable.h"
#include "structure.h"
#include "topology.h"

namespace agrimap::uav {

using Polyline = std::vector<Eigen::Vector2d>;  // map frame [m]

struct LaneOptions {
  // GeoJSON whose Point features (in the map frame / CRS) are taken in pairs, start then
  // goal, one lane per pair; empty: the lanes between adjacent detected rows.
  std::string start_goal_file;
};

// The shortest path between the graph nodes nearest `start` and `goal` along the edges'
// polylines (edge weight: length [m]). Errors: an empty graph, no path between them.
Expected<Polyline> shortest_lane(const TopoGraph& graph, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal);

// Start and goal of the lane between each pair of adjacent rows: the middle between the rows,
// at the mean of their two ends (map frame).
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> row_end_pairs(const StructureResult& s);

// The part of `path` between the planes through `start` and `goal` across the row direction.
Polyline clip_to_row_ends(const Polyline& path, const StructureResult& s,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

// The lane files (io::LaneFiles: Nav2 route GeoJSON and CSV of the graph and the lanes).
pipeline::ExportablePtr make_lane_files(LaneGraph graph, std::vector<Polyline> lanes,
                                        std::optional<GeoReference> crs);

}  // namespace agrimap::uav
