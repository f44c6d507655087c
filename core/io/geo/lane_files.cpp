#include "io/geo/lane_files.h"

#include <sstream>

#include "io/geo/geojson.h"
#include "model/atomic_file.h"

namespace agrimap::io {

LaneFiles::LaneFiles(LaneGraph graph, std::vector<Polyline> lanes, std::optional<GeoReference> crs,
                     nlohmann::json edits)
    : graph_(std::move(graph)),
      lanes_(std::move(lanes)),
      crs_(std::move(crs)),
      edits_(std::move(edits)) {}

Expected<std::vector<std::string>> LaneFiles::write(const std::string& dir,
                                                    pipeline::Context&) const {
  std::vector<std::string> files;
  auto put = [&](const std::string& name, const std::string& text) -> Status {
    files.push_back(dir + "/" + name);
    return write_file_atomically(files.back(), text);
  };
  std::ostringstream csv;
  csv.precision(12);
  csv << "lane,x,y\n";
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    for (const auto& p : lanes_[i]) csv << i << ',' << p.x() << ',' << p.y() << '\n';
  }
  const std::pair<const char*, std::string> out[] = {
      {"lane_graph.geojson", finish(format_lane_graph_geojson(graph_))},
      {"lane_graph_nodes.csv", format_lane_nodes_csv(graph_)},
      {"lane_graph_edges.csv", format_lane_edges_csv(graph_)},
      {"lanes.geojson", finish(format_paths_geojson(lanes_, graph_.frame_id))},
      {"lanes.csv", csv.str()}};
  for (const auto& [name, text] : out) {
    if (auto s = put(name, text); !s.ok()) return Error{s.error()};
  }
  return files;
}

std::size_t LaneFiles::bytes() const {
  return sizeof(*this) + product_bytes(graph_) + lanes_.size() * 64 * sizeof(Eigen::Vector2d);
}

std::string LaneFiles::finish(const std::string& geojson) const {
  auto doc = nlohmann::json::parse(geojson);
  if (crs_ && crs_->epsg > 0) {
    doc["crs"] = {
        {"type", "name"},
        {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(crs_->epsg)}}}};
  } else if (crs_) {
    doc["crs_wkt"] = crs_->wkt;  // no EPSG code: the WKT as a foreign member
  } else {
    doc["crs_note"] = "no CRS: coordinates are in the cloud's local frame [m]";
  }
  if (!edits_.is_null()) doc["properties"]["edits"] = edits_;
  return doc.dump(1) + "\n";
}

}  // namespace agrimap::io
