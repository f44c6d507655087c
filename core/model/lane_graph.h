// A lane graph: where a field robot may drive. Nodes are map-frame positions; directed edges
// are lanes between crop rows, headland turns or row ends, each with a usable width. Stored
// in a Boost.Graph adjacency_list; every node and edge carries a stable id that survives
// copies and file round trips (Nav2's route server needs ids unique across nodes and edges,
// so one counter serves both).
#pragma once

#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap {

enum class LaneEdgeKind : std::uint8_t { kLane, kHeadland, kRowEnd };
// "lane", "headland", "row_end".
const char* to_string(LaneEdgeKind kind);
std::optional<LaneEdgeKind> parse_lane_edge_kind(const std::string& text);

struct LaneNode {
  std::uint64_t id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map frame [m]
};

struct LaneEdge {
  std::uint64_t id = 0;
  double width = 0.0;  // [m] usable lane width, 0 when unknown
  LaneEdgeKind kind = LaneEdgeKind::kLane;
  bool blocked = false;      // an operator closed it: planners leave it out
  double cost_factor = 1.0;  // planners weigh it as cost_factor x length, > 0 (a slow lane)
};

class LaneGraph {
 public:
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, LaneNode, LaneEdge>;
  using Vertex = Graph::vertex_descriptor;

  std::string frame_id = "map";

  // Adds a node; without `id` it takes the next free id (one past the largest used, from 1).
  // Errors on a taken id or a non-finite position.
  Expected<std::uint64_t> add_node(const Eigen::Vector2d& position,
                                   std::optional<std::uint64_t> id = std::nullopt);
  // Adds a directed edge between two existing node ids; ids as for add_node. Errors name the
  // missing node or the taken id; width must be finite and >= 0.
  Expected<std::uint64_t> add_edge(std::uint64_t start_id, std::uint64_t end_id, LaneEdgeKind kind,
                                   double width, std::optional<std::uint64_t> id = std::nullopt);

  // Sets an edge's blocked flag and cost factor (> 0); false for an unknown id or factor.
  bool set_edge_state(std::uint64_t edge_id, bool blocked, double cost_factor);

  std::size_t node_count() const { return boost::num_vertices(graph_); }
  std::size_t edge_count() const { return boost::num_edges(graph_); }
  // Nodes in insertion order.
  std::vector<LaneNode> nodes() const;
  // Edges with their end node ids, sorted by edge id (a deterministic order for files).
  struct EdgeView {
    LaneEdge edge;
    std::uint64_t start_id = 0, end_id = 0;
  };
  std::vector<EdgeView> edges() const;
  // A graph from nodes and edges with their ids (as nodes() and edges() give them), checked
  // like add_node / add_edge (and cost_factor > 0) but in linear time.
  static Expected<LaneGraph> from_parts(const std::string& frame,
                                        const std::vector<LaneNode>& nodes,
                                        const std::vector<EdgeView>& edges);
  std::optional<LaneNode> node(std::uint64_t id) const;
  // Length of an edge [m] (straight line between its nodes).
  double length(const EdgeView& edge) const;

  const Graph& graph() const { return graph_; }
  bool operator==(const LaneGraph& other) const;

 private:
  std::optional<Vertex> vertex(std::uint64_t id) const;
  bool id_taken(std::uint64_t id) const;
  Graph graph_;
  std::uint64_t next_id_ = 1;
};

// Approximate memory of a graph [bytes], used by the step cache's budget.
std::size_t product_bytes(const LaneGraph& graph);

}  // namespace agrimap
