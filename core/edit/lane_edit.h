// Operator corrections on a LaneGraph product. Like the grid edits they are stored in the map
// frame [m], not by id: a node is the one nearest `at` within `tolerance`, an edge the one(s)
// between the nodes found at its two end positions (both directions of a two-way lane), so an
// edit still finds its node after a re-run renumbers the graph. An edit whose node or edge
// is no longer there is reported (EditOutcome::problem), never dropped from the project.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "model/expected.h"
#include "model/lane_graph.h"

namespace agrimap::edit {

constexpr double kLaneTolerance = 0.3;  // [m] default search radius for a node

// The node at `at` goes to `to` (its edges follow).
struct LaneMoveNode {
  Eigen::Vector2d at = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
};
// A new node without edges at `at`; refused when a node is already within the tolerance.
struct LaneAddNode {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  // [m]
};
// The node at `at` and its edges go.
struct LaneDeleteNode {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  // [m]
};
// An edge between the nodes at `from` and `to`, both directions unless `one_way`.
struct LaneAddEdge {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  LaneEdgeKind kind = LaneEdgeKind::kLane;
  double width = 0.0;  // [m] >= 0, 0 unknown
  bool one_way = false;
};
// The edges between the nodes at `from` and `to` go (both directions).
struct LaneDeleteEdge {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
};
// A new node at `at` replaces each edge between `from` and `to` by two (same kind, width,
// state); e.g. to route a lane around an obstacle after moving the new node.
struct LaneSplitEdge {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d at = Eigen::Vector2d::Zero();                                  // [m]
};
// Closes (or reopens) the edges between `from` and `to`.
struct LaneBlockEdge {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  bool blocked = true;
};
// Weighs the edges between `from` and `to` as factor x length (a passable but slow lane).
struct LaneEdgeCost {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  double factor = 1.0;                                                           // > 0
};
// A lane to plan from `start` to `goal`. With any of these on a product, the re-planned lanes
// are exactly these routes, in order; without, the ends of the run's own lanes are re-planned.
struct LaneRoutePoints {
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), goal = Eigen::Vector2d::Zero();  // [m]
};

using LaneOp = std::variant<LaneMoveNode, LaneAddNode, LaneDeleteNode, LaneAddEdge, LaneDeleteEdge,
                            LaneSplitEdge, LaneBlockEdge, LaneEdgeCost, LaneRoutePoints>;

struct LaneEdit {
  LaneOp op;
  double tolerance = kLaneTolerance;  // [m] > 0, how far from a stored position a node may be
};

// "lane_move_node", "lane_add_node", "lane_delete_node", "lane_add_edge", "lane_delete_edge",
// "lane_split_edge", "lane_block_edge", "lane_edge_cost", "lane_route".
const char* lane_kind_name(const LaneOp& op);

// A lane graph being edited: nodes and edges as LaneGraph gives them, ids kept, new ids one
// past the largest.
struct LaneParts {
  std::string frame;
  std::vector<LaneNode> nodes;
  std::vector<LaneGraph::EdgeView> edges;
  std::uint64_t next_id = 1;
};
LaneParts to_parts(const LaneGraph& graph);
Expected<LaneGraph> to_graph(const LaneParts& parts);

// Applies `edit` to `parts`; returns how many nodes and edges it changed, or why it does not
// apply (no node within the tolerance, no edge between the nodes, ...). A LaneRoutePoints
// edit changes nothing here (0): the planner reads it.
Expected<std::size_t> apply_lane_edit(const LaneEdit& edit, LaneParts& parts);

}  // namespace agrimap::edit
