#include "lanes.h"

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/geo/geojson.h"
#include "model/atomic_file.h"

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

class LaneFiles : public pipeline::Exportable {
 public:
  LaneFiles(LaneGraph g, std::vector<Polyline> lanes, std::optional<GeoReference> crs)
      : graph_(std::move(g)), lanes_(std::move(lanes)), crs_(std::move(crs)) {}

  Expected<std::vector<std::string>> write(const std::string& dir,
                                           pipeline::Context&) const override {
    std::vector<std::string> files;
    auto put = [&](const std::string& name, const std::string& text) -> Status {
      files.push_back(dir + "/" + name);
      return write_file_atomically(files.back(), text);
    };
    if (auto s = put("lane_graph.geojson", with_crs(io::format_lane_graph_geojson(graph_)));
        !s.ok())
      return Error{s.error()};
    if (auto s = put("lane_graph_nodes.csv", io::format_lane_nodes_csv(graph_)); !s.ok())
      return Error{s.error()};
    if (auto s = put("lane_graph_edges.csv", io::format_lane_edges_csv(graph_)); !s.ok())
      return Error{s.error()};
    if (auto s = put("lanes.geojson", with_crs(io::format_paths_geojson(lanes_, graph_.frame_id)));
        !s.ok())
      return Error{s.error()};
    std::ostringstream csv;
    csv.precision(12);
    csv << "lane,x,y\n";
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
      for (const auto& p : lanes_[i]) csv << i << ',' << p.x() << ',' << p.y() << '\n';
    }
    if (auto s = put("lanes.csv", csv.str()); !s.ok()) return Error{s.error()};
    return files;
  }
  std::size_t bytes() const override {
    return sizeof(*this) + product_bytes(graph_) + lanes_.size() * 64 * sizeof(Eigen::Vector2d);
  }

 private:
  std::string with_crs(const std::string& text) const {
    auto doc = nlohmann::json::parse(text);
    if (crs_ && crs_->epsg > 0) {
      doc["crs"] = {
          {"type", "name"},
          {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(crs_->epsg)}}}};
    } else if (crs_) {
      doc["crs_wkt"] = crs_->wkt;  // no EPSG code: the WKT as a foreign member
    } else {
      doc["crs_note"] = "no CRS: coordinates are in the cloud's local frame [m]";
    }
    return doc.dump(1) + "\n";
  }
  LaneGraph graph_;
  std::vector<Polyline> lanes_;
  std::optional<GeoReference> crs_;
};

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
  return std::make_shared<LaneFiles>(std::move(graph), std::move(lanes), std::move(crs));
}

}  // namespace agrimap::uav
