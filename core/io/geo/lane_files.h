// The files of a lane graph and its lanes, in the map's CRS: lane_graph.geojson (Nav2 route
// graph), lane_graph_nodes.csv, lane_graph_edges.csv, lanes.geojson (LineStrings) and
// lanes.csv ("lane,x,y"). GeoJSON carries the CRS as a `crs` member (EPSG URN, what GDAL
// reads) or, without a CRS, "crs_note": "no CRS ...". Made by uav_lanes' lanes step, and again
// by the lane-graph edits with the edits listed in both GeoJSON files' properties.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/lane_graph.h"
#include "model/occupancy_grid.h"
#include "pipeline/exportable.h"

namespace agrimap::io {

class LaneFiles : public pipeline::Exportable {
 public:
  using Polyline = std::vector<Eigen::Vector2d>;  // map frame [m]
  // `edits`: a JSON array written as properties.edits of both GeoJSON files (null: none).
  LaneFiles(LaneGraph graph, std::vector<Polyline> lanes, std::optional<GeoReference> crs,
            nlohmann::json edits = nullptr);
  Expected<std::vector<std::string>> write(const std::string& dir,
                                           pipeline::Context& ctx) const override;
  std::size_t bytes() const override;
  const std::optional<GeoReference>& crs() const { return crs_; }

 private:
  std::string finish(const std::string& geojson) const;
  LaneGraph graph_;
  std::vector<Polyline> lanes_;
  std::optional<GeoReference> crs_;
  nlohmann::json edits_;
};

}  // namespace agrimap::io
