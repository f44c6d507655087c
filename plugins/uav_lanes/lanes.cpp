#include "lanes.h"

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "io/geo/lane_files.h"

namespace agrimap::uav {

using Vertex = TopoGraph::vertex_descriptor;

namespace {

Vertex nearest(const TopoGraph& g, const Eigen::Vector2d& p) {
  Vertex best = 0;
  double d = 1e300;
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    if (boost::out_degree(v, g) == 0) continue;
    const double e = (g[v].position - p).squaredNorm();
    if (e < d) d = e, best = v;
  }
  return best;
}

}  // namespace

Expected<Polyline> shortest_lane(const TopoGraph& g, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& goal) {
  if (boost::num_edges(g) == 0) return Error{"lanes: the lane graph has no edges"};
  const Vertex s = nearest(g, start), t = nearest(g, goal);
  std::vector<Vertex> pred(boost::num_vertices(g));
  std::vector<double> dist(boost::num_vertices(g));
  boost::dijkstra_shortest_paths(g, s,
                                 boost::predecessor_map(pred.data())
                                     .distance_map(dist.data())
                                     .weight_map(boost::get(&TopoEdge::length, g)));
  if (t != s && pred[t] == t) return Error{"lanes: no path between the start and the goal"};
  std::vector<Vertex> chain = {t};
  while (chain.back() != s) chain.push_back(pred[chain.back()]);
  std::reverse(chain.begin(), chain.end());
  Polyline out = {g[s].position};
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const Vertex u = chain[i], v = chain[i + 1];
    const TopoEdge* best = nullptr;
    for (auto e : boost::make_iterator_range(boost::out_edges(u, g))) {
      if (boost::target(e, g) == v && (!best || g[e].length < best->length)) best = &g[e];
    }
    Polyline piece = best->polyline;
    if ((piece.front() - g[u].position).norm() > (piece.back() - g[u].position).norm()) {
      std::reverse(piece.begin(), piece.end());
    }
    out.insert(out.end(), piece.begin(), piece.end());
  }
  out.push_back(g[t].position);
  return out;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> row_end_pairs(const StructureResult& s) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  for (std::size_t i = 0; i + 1 < s.rows.size(); ++i) {
    const RowBand &a = s.rows[i], &b = s.rows[i + 1];
    const double x = 0.5 * (a.x_max + b.x_min);
    out.emplace_back(s.to_map({x, 0.5 * (a.y_min + b.y_min)}),
                     s.to_map({x, 0.5 * (a.y_max + b.y_max)}));
  }
  return out;
}

Polyline clip_to_row_ends(const Polyline& path, const StructureResult& s,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  double y0 = s.to_rotated(start).y(), y1 = s.to_rotated(goal).y();
  if (y0 > y1) std::swap(y0, y1);
  Polyline out;
  for (const auto& p : path) {
    const double y = s.to_rotated(p).y();
    if (y >= y0 && y <= y1) out.push_back(p);
  }
  return out;
}

pipeline::ExportablePtr make_lane_files(LaneGraph graph, std::vector<Polyline> lanes,
                                        std::optional<GeoReference> crs) {
  return std::make_shared<io::LaneFiles>(std::move(graph), std::move(lanes), std::move(crs));
}

}  // namespace agrimap::uav
