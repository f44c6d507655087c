// Topological map (paper Sec. 2.5): the ridge of the distance field of the free space of a
// structure map (its medial axis, the Voronoi diagram of the obstacles), as a Boost.Graph
// graph with metric positions and widths, pruned as Schwertfeger and Birk (2016) do: end
// segments shorter than min_end_length and edges narrower than min_width go.
#pragma once

#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>
#include <vector>

#include "model/expected.h"
#include "model/lane_graph.h"
#include "model/occupancy_grid.h"

namespace agrimap::uav {

struct TopologyOptions {
  double min_end_length = 2.0;  // [m] end segments shorter than this are pruned
  double min_width = 0.5;       // [m] edges whose narrowest free width is below this go
};

struct TopoNode {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map frame [m]
};
struct TopoEdge {
  std::vector<Eigen::Vector2d> polyline;  // map frame [m], from the source node to the target
  double length = 0.0;                    // [m] along the polyline
  double width = 0.0;                     // [m] narrowest free width (2 x distance field)
};
using TopoGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, TopoNode, TopoEdge>;

// Free cells (value 0) of the structure map, 8-connected skeleton (Zhang-Suen thinning) as a
// 0/1 mask in grid order; occupied and unknown cells are obstacles.
std::vector<std::uint8_t> free_space_skeleton(const OccupancyGrid& map,
                                              std::vector<float>* distance_m = nullptr);

struct TopologyResult {
  TopoGraph graph;
  std::size_t pruned_ends = 0, pruned_narrow = 0;  // edges removed by each rule
  std::size_t islands = 0;  // edges dropped with parts not connected to the largest one
};

// Keeps the connected part with the most edge length. Errors: an invalid map, no free space.
Expected<TopologyResult> compute_topology(const OccupancyGrid& map, const TopologyOptions& options);

// The graph as a LaneGraph (both directions of every edge, polyline vertices about
// `spacing` [m] apart as nodes), in `frame`.
Expected<LaneGraph> to_lane_graph(const TopoGraph& graph, const std::string& frame,
                                  double spacing = 1.0);

}  // namespace agrimap::uav

namespace agrimap::uav {
// Approximate memory [bytes], for the step cache.
inline std::size_t product_bytes(const TopologyResult& t) {
  std::size_t n = sizeof(t) + boost::num_vertices(t.graph) * 64;
  for (auto e : boost::make_iterator_range(boost::edges(t.graph))) {
    n += 64 + t.graph[e].polyline.size() * sizeof(Eigen::Vector2d);
  }
  return n;
}
}  // namespace agrimap::uav
