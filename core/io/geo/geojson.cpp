#include "io/geo/geojson.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>
#include <unordered_map>

#include "io/atomic_file.h"
#include "model/text_fields.h"
#include "pipeline/version.h"

namespace agrimap::io {
namespace {

using nlohmann::json;

// [x, y] or [x, y, z] -> the point; false when it is not.
bool parse_position(const json& j, Eigen::Vector2d* p) {
  if (!j.is_array() || j.size() < 2 || !j[0].is_number() || !j[1].is_number()) return false;
  *p = {j[0].get<double>(), j[1].get<double>()};
  return p->allFinite();
}

bool parse_line(const json& j, Polyline2* line) {
  if (!j.is_array()) return false;
  for (const auto& c : j) {
    Eigen::Vector2d p;
    if (!parse_position(c, &p)) return false;
    line->push_back(p);
  }
  return true;
}

// The outer ring without its closing vertex.
bool parse_polygon(const json& j, Polyline2* ring) {
  if (!j.is_array() || j.empty() || !parse_line(j[0], ring)) return false;
  if (ring->size() > 1 && ring->front() == ring->back()) ring->pop_back();
  return true;
}

// Fills `f` from a geometry object; returns "" or what is wrong.
std::string parse_geometry(const json& g, GeoFeature* f) {
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string()) {
    return "geometry has no type";
  }
  f->geometry_type = g["type"].get<std::string>();
  if (f->geometry_type == "GeometryCollection") return "GeometryCollection is not supported";
  if (!g.contains("coordinates")) return f->geometry_type + " has no coordinates";
  const json& c = g["coordinates"];
  const std::string& t = f->geometry_type;
  bool ok = c.is_array();
  if (t == "Point") {
    Eigen::Vector2d p;
    ok = parse_position(c, &p);
    if (ok) f->parts.push_back({p});
  } else if (t == "MultiPoint") {
    Polyline2 pts;
    ok = parse_line(c, &pts);
    for (const auto& p : pts) f->parts.push_back({p});
  } else if (t == "LineString" || t == "Polygon") {
    f->parts.emplace_back();
    ok = t == "LineString" ? parse_line(c, &f->parts.back()) : parse_polygon(c, &f->parts.back());
  } else if (t == "MultiLineString" || t == "MultiPolygon") {
    for (std::size_t i = 0; ok && i < c.size(); ++i) {
      f->parts.emplace_back();
      ok = t == "MultiLineString" ? parse_line(c[i], &f->parts.back())
                                  : parse_polygon(c[i], &f->parts.back());
    }
  } else {
    return "unknown geometry type '" + t + "'";
  }
  return ok ? "" : t + " coordinates are not [x, y] numbers";
}

std::string feature_name(const json& feature, std::size_t index) {
  const json props = feature.value("properties", json::object());
  if (props.is_object()) {
    if (props.contains("name") && props["name"].is_string()) return props["name"];
    if (props.contains("id") && (props["id"].is_number() || props["id"].is_string())) {
      return props["id"].is_string() ? props["id"].get<std::string>() : props["id"].dump();
    }
  }
  return "#" + std::to_string(index);
}

double polyline_length(const Polyline2& line) {
  double s = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) s += (line[i] - line[i - 1]).norm();
  return s;
}

// Node positions by id, looked up once: LaneGraph::node() and length() search the nodes
// linearly, which is quadratic over the 10^4-10^5 edges of a 1.6 ha field's graph (seconds).
std::unordered_map<std::uint64_t, Eigen::Vector2d> node_positions(const LaneGraph& graph) {
  std::unordered_map<std::uint64_t, Eigen::Vector2d> at;
  for (const auto& n : graph.nodes()) at.emplace(n.id, n.position);
  return at;
}

json line_coordinates(const Polyline2& line) {
  json c = json::array();
  for (const auto& p : line) c.push_back({p.x(), p.y()});
  return c;
}

json provenance_json(const ExportProvenance& p) {
  json j = {{"agrimap_version", p.agrimap_version.empty() ? kVersion : p.agrimap_version}};
  if (!p.pipeline.empty()) j["pipeline"] = p.pipeline;
  if (!p.parameters_json.empty()) {
    const json params = json::parse(p.parameters_json, nullptr, false);
    j["parameters"] = params.is_discarded() ? json(p.parameters_json) : params;
  }
  if (!p.input_hashes.empty()) j["inputs"] = p.input_hashes;
  return j;
}

Expected<json> read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open"};
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return Error{path + ": not valid JSON"};
  return doc;
}

}  // namespace

Expected<std::vector<GeoFeature>> read_geojson_features(const std::string& path) {
  auto doc = read_json_file(path);
  if (!doc.ok()) return Error{doc.error()};
  if (!doc->is_object() || !doc->contains("type") || !(*doc)["type"].is_string()) {
    return Error{path + ": not GeoJSON (no \"type\")"};
  }
  json features = json::array();
  const std::string type = (*doc)["type"];
  if (type == "FeatureCollection") {
    if (!doc->contains("features") || !(*doc)["features"].is_array()) {
      return Error{path + ": FeatureCollection has no \"features\" array"};
    }
    features = (*doc)["features"];
  } else if (type == "Feature") {
    features.push_back(*doc);
  } else {
    features.push_back({{"type", "Feature"}, {"geometry", *doc}});
  }
  std::vector<GeoFeature> out;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const json& f = features[i];
    if (!f.is_object()) return Error{path + ": feature " + std::to_string(i) + " is no object"};
    if (!f.contains("geometry") || f["geometry"].is_null()) continue;
    GeoFeature feature;
    feature.name = feature_name(f, i);
    if (auto why = parse_geometry(f["geometry"], &feature); !why.empty()) {
      return Error{path + ": feature " + std::to_string(i) + ": " + why};
    }
    out.push_back(std::move(feature));
  }
  return out;
}

Expected<std::vector<Polyline2>> read_geojson_parts(const std::string& path,
                                                    const std::string& family) {
  auto features = read_geojson_features(path);
  if (!features.ok()) return Error{features.error()};
  const std::string single = family == "line" ? "LineString" : "Polygon";
  std::vector<Polyline2> parts;
  for (const auto& f : *features) {
    if (f.geometry_type != single && f.geometry_type != "Multi" + single) continue;
    for (const auto& p : f.parts) {
      if (!p.empty()) parts.push_back(p);
    }
  }
  if (parts.empty()) {
    return Error{path + ": no " + single + " or Multi" + single + " feature"};
  }
  return parts;
}

std::string format_paths_geojson(const std::vector<Polyline2>& paths, const std::string& frame,
                                 const ExportProvenance& provenance) {
  json features = json::array();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string name = paths.size() == 1 ? "path" : "path_" + std::to_string(i);
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "LineString"}, {"coordinates", line_coordinates(paths[i])}}},
         {"properties",
          {{"id", i}, {"name", name}, {"frame", frame}, {"length_m", polyline_length(paths[i])}}}});
  }
  const json doc = {{"type", "FeatureCollection"},
                    {"name", "paths"},
                    {"properties", {{"provenance", provenance_json(provenance)}}},
                    {"features", features}};
  return doc.dump(2) + "\n";
}

Status write_trajectory_geojson(const Trajectory& trajectory, const std::string& path,
                                const ExportProvenance& provenance) {
  if (trajectory.poses.empty()) return Error{path + ": the trajectory has no pose"};
  Polyline2 line;
  for (const auto& p : trajectory.poses) line.push_back(p.position().head<2>());
  json doc = json::parse(format_paths_geojson({line}, trajectory.frame_id, provenance));
  doc["features"][0]["properties"]["start_stamp"] = trajectory.poses.front().stamp;
  doc["features"][0]["properties"]["end_stamp"] = trajectory.poses.back().stamp;
  return write_file_atomically(path, doc.dump(2) + "\n");
}

std::string format_lane_graph_geojson(const LaneGraph& graph, const ExportProvenance& provenance) {
  json features = json::array();
  for (const auto& n : graph.nodes()) {
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "Point"}, {"coordinates", {n.position.x(), n.position.y()}}}},
         {"properties", {{"id", n.id}, {"frame", graph.frame_id}}}});
  }
  const auto at = node_positions(graph);
  for (const auto& e : graph.edges()) {
    const Eigen::Vector2d &a = at.at(e.start_id), &b = at.at(e.end_id);  // edges join nodes
    json meta = {
        {"kind", to_string(e.edge.kind)}, {"width_m", e.edge.width}, {"length_m", (b - a).norm()}};
    // Only edited edges carry these, so unedited graphs keep their bytes.
    if (e.edge.blocked) meta["blocked"] = true;
    if (e.edge.cost_factor != 1.0) meta["cost_factor"] = e.edge.cost_factor;
    features.push_back(
        {{"type", "Feature"},
         {"geometry",
          {{"type", "MultiLineString"}, {"coordinates", json::array({line_coordinates({a, b})})}}},
         {"properties",
          {{"id", e.edge.id}, {"startid", e.start_id}, {"endid", e.end_id}, {"metadata", meta}}}});
  }
  const json doc = {{"type", "FeatureCollection"},
                    {"name", "graph"},
                    {"properties", {{"provenance", provenance_json(provenance)}}},
                    {"features", features}};
  return doc.dump(2) + "\n";
}

Status write_lane_graph_geojson(const LaneGraph& graph, const std::string& path,
                                const ExportProvenance& provenance) {
  return write_file_atomically(path, format_lane_graph_geojson(graph, provenance));
}

namespace {

// properties[key] as an id (a non-negative integer); false when absent or not one.
bool read_id(const json& props, const char* key, std::uint64_t* id) {
  if (!props.contains(key) || !props[key].is_number_integer() || props[key].get<long long>() < 0) {
    return false;
  }
  *id = props[key].get<std::uint64_t>();
  return true;
}

}  // namespace

Expected<LaneGraph> read_lane_graph_geojson(const std::string& path) {
  auto doc = read_json_file(path);
  if (!doc.ok()) return Error{doc.error()};
  if (!doc->is_object() || doc->value("type", "") != "FeatureCollection" ||
      !doc->contains("features") || !(*doc)["features"].is_array()) {
    return Error{path + ": not a GeoJSON FeatureCollection"};
  }
  const json& features = (*doc)["features"];
  LaneGraph graph;
  bool frame_set = false;
  // Nodes first: edges may come before the nodes they join.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < features.size(); ++i) {
      const std::string where = path + ": feature " + std::to_string(i);
      const json& f = features[i];
      const json props = f.is_object() ? f.value("properties", json::object()) : json();
      if (!props.is_object()) return Error{where + ": no properties object"};
      const bool is_edge = props.contains("startid") || props.contains("endid");
      if ((pass == 0) == is_edge) continue;
      std::uint64_t id = 0;
      if (!read_id(props, "id", &id)) return Error{where + ": no integer 'id'"};
      if (!is_edge) {
        GeoFeature point;
        const json geometry = f.value("geometry", json());
        if (!parse_geometry(geometry, &point).empty() || point.geometry_type != "Point") {
          return Error{where + ": a node must be a Point with [x, y] coordinates"};
        }
        if (!frame_set && props.contains("frame") && props["frame"].is_string()) {
          graph.frame_id = props["frame"];
          frame_set = true;
        }
        if (auto s = graph.add_node(point.parts[0][0], id); !s.ok()) {
          return Error{where + ": " + s.error()};
        }
        continue;
      }
      std::uint64_t start = 0, end = 0;
      if (!read_id(props, "startid", &start) || !read_id(props, "endid", &end)) {
        return Error{where + ": an edge needs integer 'startid' and 'endid'"};
      }
      LaneEdgeKind kind = LaneEdgeKind::kLane;
      double width = 0.0;
      const json meta = props.value("metadata", json::object());
      if (meta.is_object() && meta.contains("kind")) {
        const auto k = meta["kind"].is_string() ? parse_lane_edge_kind(meta["kind"]) : std::nullopt;
        if (!k) return Error{where + ": metadata 'kind' must be lane, headland or row_end"};
        kind = *k;
      }
      if (meta.is_object() && meta.contains("width_m")) {
        if (!meta["width_m"].is_number()) return Error{where + ": metadata 'width_m' is no number"};
        width = meta["width_m"];
      }
      if (auto s = graph.add_edge(start, end, kind, width, id); !s.ok()) {
        return Error{where + ": " + s.error()};
      }
      if (meta.is_object() && (meta.contains("blocked") || meta.contains("cost_factor"))) {
        const json blocked = meta.value("blocked", json(false));
        const json factor = meta.value("cost_factor", json(1.0));
        if (!blocked.is_boolean() || !factor.is_number() || !(factor.get<double>() > 0.0)) {
          return Error{where + ": metadata 'blocked' must be a boolean, 'cost_factor' > 0"};
        }
        graph.set_edge_state(id, blocked.get<bool>(), factor.get<double>());
      }
    }
  }
  return graph;
}

std::string format_lane_nodes_csv(const LaneGraph& graph) {
  std::string s = "id,x,y\n";
  for (const auto& n : graph.nodes()) {
    s += std::to_string(n.id) + "," + format_number(n.position.x()) + "," +
         format_number(n.position.y()) + "\n";
  }
  return s;
}

std::string format_lane_edges_csv(const LaneGraph& graph) {
  std::string s = "id,start_id,end_id,kind,width_m,length_m,blocked,cost_factor\n";
  const auto at = node_positions(graph);
  for (const auto& e : graph.edges()) {
    const double length = (at.at(e.end_id) - at.at(e.start_id)).norm();
    s += std::to_string(e.edge.id) + "," + std::to_string(e.start_id) + "," +
         std::to_string(e.end_id) + "," + to_string(e.edge.kind) + "," +
         format_number(e.edge.width) + "," + format_number(length) + "," +
         (e.edge.blocked ? "1" : "0") + "," + format_number(e.edge.cost_factor) + "\n";
  }
  return s;
}

}  // namespace agrimap::io
