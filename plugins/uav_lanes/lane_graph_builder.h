// Builds a LaneGraph in linear time. LaneGraph::add_node / add_edge look every id up among
// all nodes and edges (linear each), which is quadratic for the 10^4-10^5 nodes of a 1.6 ha
// field (seconds of the topology and lanes steps); this hands out the same ids in the same
// order (nodes and edges share one counter from 1, as add_node / add_edge do) and builds the
// graph once with LaneGraph::from_parts, so the products are the same.
#pragma once

#include <string>
#include <vector>

#include "model/lane_graph.h"

namespace agrimap::uav {

class LaneGraphBuilder {
 public:
  // A node at `position` (map frame [m]); its id.
  std::uint64_t node(const Eigen::Vector2d& position) {
    nodes_.push_back({next_id_, position});
    return next_id_++;
  }
  // A lane edge from node `start` to node `end`, `width` [m] (0: unknown).
  void edge(std::uint64_t start, std::uint64_t end, double width) {
    LaneGraph::EdgeView e;
    e.edge.id = next_id_++;
    e.edge.width = width;
    e.edge.kind = LaneEdgeKind::kLane;
    e.start_id = start;
    e.end_id = end;
    edges_.push_back(e);
  }
  // The graph in `frame`; errors as LaneGraph::from_parts (a non-finite position, ...).
  Expected<LaneGraph> build(const std::string& frame) const {
    return LaneGraph::from_parts(frame, nodes_, edges_);
  }

 private:
  std::uint64_t next_id_ = 1;
  std::vector<LaneNode> nodes_;
  std::vector<LaneGraph::EdgeView> edges_;
};

}  // namespace agrimap::uav
