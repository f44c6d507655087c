#include "model/lane_route.h"

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <limits>

namespace agrimap {

namespace {

using Graph = LaneGraph::Graph;
using Vertex = LaneGraph::Vertex;
using EdgeDesc = Graph::edge_descriptor;

struct Open {
  const Graph* g = nullptr;
  bool operator()(const EdgeDesc& e) const { return !(*g)[e].blocked; }
};

double edge_length(const Graph& g, const EdgeDesc& e) {
  return (g[boost::target(e, g)].position - g[boost::source(e, g)].position).norm();
}

}  // namespace

Expected<LaneRoute> plan_lane_route(const LaneGraph& lane_graph, const Eigen::Vector2d& start,
                                    const Eigen::Vector2d& goal) {
  const Graph& g = lane_graph.graph();
  std::vector<char> open(boost::num_vertices(g), 0);
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    if (g[*e].blocked) continue;
    open[boost::source(*e, g)] = open[boost::target(*e, g)] = 1;
  }
  auto nearest = [&](const Eigen::Vector2d& p) {
    std::optional<Vertex> best;
    double d = std::numeric_limits<double>::infinity();
    for (Vertex v = 0; v < open.size(); ++v) {
      const double e = (g[v].position - p).squaredNorm();
      if (open[v] && e < d) d = e, best = v;
    }
    return best;
  };
  const auto s = nearest(start), t = nearest(goal);
  if (!s || !t) return Error{"lanes: the lane graph has no open (unblocked) edge"};
  const boost::filtered_graph<Graph, Open> fg(g, Open{&g});
  auto weight = boost::make_function_property_map<EdgeDesc>(
      [&g](const EdgeDesc& e) { return g[e].cost_factor * edge_length(g, e); });
  std::vector<Vertex> pred(boost::num_vertices(g));
  std::vector<double> dist(boost::num_vertices(g));
  boost::dijkstra_shortest_paths(
      fg, *s, boost::predecessor_map(pred.data()).distance_map(dist.data()).weight_map(weight));
  if (*t != *s && pred[*t] == *t) {
    return Error{"lanes: no open route between the start and the goal"};
  }
  std::vector<Vertex> chain = {*t};
  while (chain.back() != *s) chain.push_back(pred[chain.back()]);
  LaneRoute route;
  route.cost = dist[*t];
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if (!route.polyline.empty()) route.length += (g[*it].position - route.polyline.back()).norm();
    route.node_ids.push_back(g[*it].id);
    route.polyline.push_back(g[*it].position);
  }
  return route;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lane_chain_ends(const LaneGraph& lanes) {
  const Graph& g = lanes.graph();
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  for (Vertex v = 0; v < boost::num_vertices(g); ++v) {
    if (boost::in_degree(v, g) != 0 || boost::out_degree(v, g) == 0) continue;
    Vertex u = v;
    std::size_t steps = 0;  // a chain visits each node once; guards against a cycle
    while (boost::out_degree(u, g) > 0 && steps++ < boost::num_vertices(g)) {
      u = boost::target(*boost::out_edges(u, g).first, g);
    }
    out.emplace_back(g[v].position, g[u].position);
  }
  return out;
}

LaneGraph lanes_graph(const std::vector<LaneRoute>& routes, const std::string& frame) {
  LaneGraph out;
  out.frame_id = frame;
  for (const auto& r : routes) {
    std::optional<std::uint64_t> prev;
    for (const auto& p : r.polyline) {
      const std::uint64_t id = *out.add_node(p);
      if (prev) (void)out.add_edge(*prev, id, LaneEdgeKind::kLane, 0.0);
      prev = id;
    }
  }
  return out;
}

}  // namespace agrimap
