// Routes on a LaneGraph (the UAV paper's Sec. 2.5 planner, on any lane graph): Boost's
// Dijkstra with edge weight cost_factor x length [m]; blocked edges are left out. The GUI
// re-plans with it after every lane-graph edit, `agrimap-cli run` after replaying them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "model/expected.h"
#include "model/lane_graph.h"

namespace agrimap {

struct LaneRoute {
  std::vector<std::uint64_t> node_ids;    // from the start's node to the goal's
  std::vector<Eigen::Vector2d> polyline;  // their positions, map frame [m]
  double cost = 0.0;                      // sum of cost_factor x length [m]
  double length = 0.0;                    // [m] along the route
};

// The cheapest route between the nodes nearest `start` and `goal` (map frame [m]) among the
// nodes with an open (not blocked) edge. Errors: no open edge, no route between them.
Expected<LaneRoute> plan_lane_route(const LaneGraph& graph, const Eigen::Vector2d& start,
                                    const Eigen::Vector2d& goal);

// The chains of a lanes product (a LaneGraph of disjoint paths, as uav_lanes' "lanes"): the
// first and last node of each, in the order of their first nodes.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lane_chain_ends(const LaneGraph& lanes);

// Routes as a lanes product: one chain of new nodes and edges (kind lane) per route.
LaneGraph lanes_graph(const std::vector<LaneRoute>& routes, const std::string& frame);

}  // namespace agrimap
