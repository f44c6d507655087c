// GeoJSON (RFC 7946 structure, planar map-frame coordinates [m]) through nlohmann::json:
// reading the line and polygon features that evaluation takes as references, writing paths
// as LineString features, and lane graphs in the graph format of Nav2's route server
// (nav2_route GeoJsonGraphFileLoader): nodes are Point features with properties {id, frame},
// edges MultiLineString features with properties {id, startid, endid, metadata}, ids unique
// across nodes and edges. Edge metadata here: kind (lane | headland | row_end), width_m,
// length_m, and for edited edges blocked (true) and cost_factor (!= 1). Provenance goes into the
// collection's "properties" (a foreign member GeoJSON readers ignore).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/provenance.h"
#include "model/expected.h"
#include "model/lane_graph.h"
#include "model/trajectory.h"

namespace agrimap::io {

using Polyline2 = std::vector<Eigen::Vector2d>;  // map frame [m]

// The geometry of one feature: `parts` are the lines of a (Multi)LineString, the outer rings
// of a (Multi)Polygon (holes dropped, closing vertex removed) or one single-vertex part per
// Point / MultiPoint coordinate.
struct GeoFeature {
  std::string geometry_type;  // "LineString", "Polygon", ...
  std::vector<Polyline2> parts;
  std::string name;  // properties.name, else properties.id as text, else "#<index>"
};

// Every feature with a geometry of a FeatureCollection, a single Feature or a bare geometry.
// Errors name the file and the feature index (bad JSON, wrong types, coordinates that are not
// [x, y(, z)] numbers). GeometryCollections are refused.
Expected<std::vector<GeoFeature>> read_geojson_features(const std::string& path);
// The parts of the features of the given geometry family ("line": LineString and
// MultiLineString, "polygon": Polygon and MultiPolygon); an error names the file when it has
// none.
Expected<std::vector<Polyline2>> read_geojson_parts(const std::string& path,
                                                    const std::string& family);

// A FeatureCollection with one LineString feature per path (properties: id, name = "path"
// or "path_<i>", length_m), provenance in the collection's properties.
std::string format_paths_geojson(const std::vector<Polyline2>& paths, const std::string& frame,
                                 const ExportProvenance& provenance = {});
// The trajectory's x y positions as one LineString (properties also carry the first and last
// stamp), written atomically.
Status write_trajectory_geojson(const Trajectory& trajectory, const std::string& path,
                                const ExportProvenance& provenance = {});

// The lane graph as a Nav2 route graph FeatureCollection (nodes first, then edges by id).
std::string format_lane_graph_geojson(const LaneGraph& graph,
                                      const ExportProvenance& provenance = {});
Status write_lane_graph_geojson(const LaneGraph& graph, const std::string& path,
                                const ExportProvenance& provenance = {});
// Reads a Nav2 route graph: Point features are nodes, features with properties startid and
// endid are edges (kind and width from metadata when present, else lane and 0). The frame is
// the first node's "frame". Errors name the file and the feature (missing or duplicate ids,
// edges to unknown nodes, unknown kinds).
Expected<LaneGraph> read_lane_graph_geojson(const std::string& path);

// The lane graph as two CSV tables: nodes "id,x,y" and edges
// "id,start_id,end_id,kind,width_m,length_m,blocked,cost_factor" (blocked 0 or 1).
std::string format_lane_nodes_csv(const LaneGraph& graph);
std::string format_lane_edges_csv(const LaneGraph& graph);

}  // namespace agrimap::io
