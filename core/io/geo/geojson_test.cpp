// GeoJSON: lane graphs in Nav2's route graph format round-trip with ids, kinds and widths;
// the properties Nav2's loader reads are all there; references read from lines and polygons;
// errors name the file and feature.
#include "io/geo/geojson.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "io/export.h"
#include "io/io_test_util.h"

namespace agrimap::io {
namespace {

using nlohmann::json;

// Two 20 m lanes 1.5 m apart joined by a headland turn and a row end.
LaneGraph field_graph() {
  LaneGraph g;
  g.frame_id = "odom";
  const auto a = *g.add_node({0, 0}), b = *g.add_node({0, 20});
  const auto c = *g.add_node({1.5, 20}), d = *g.add_node({1.5, 0});
  EXPECT_TRUE(g.add_edge(a, b, LaneEdgeKind::kLane, 1.2).ok());
  EXPECT_TRUE(g.add_edge(b, c, LaneEdgeKind::kHeadland, 3.0).ok());
  EXPECT_TRUE(g.add_edge(c, d, LaneEdgeKind::kLane, 1.25).ok());
  EXPECT_TRUE(g.add_edge(d, a, LaneEdgeKind::kRowEnd, 0.5).ok());
  EXPECT_TRUE(g.set_edge_state(7, true, 1.0));  // an operator's corrections
  EXPECT_TRUE(g.set_edge_state(8, false, 2.5));
  return g;
}

TEST(GeoJson, LaneGraphRoundTripsThroughNav2RouteFormat) {
  const std::string dir = test::temp_dir("geojson_graph");
  const LaneGraph g = field_graph();
  ExportProvenance prov{"1.2.3", "lanes@1", "{\"spacing\": 1.5}", {{"in.bag", "xxh3:00"}}};
  auto files = export_product_files(pipeline::Product::make(g, 1), "lanes", dir, prov);
  ASSERT_TRUE(files.ok()) << files.error();
  ASSERT_EQ(files->size(), 3u);
  auto back = read_lane_graph_geojson((*files)[0]);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_TRUE(*back == g);
  EXPECT_EQ(back->frame_id, "odom");

  const json doc = json::parse(test::read_bytes((*files)[0]));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  EXPECT_EQ(doc["properties"]["provenance"]["pipeline"], "lanes@1");
  EXPECT_EQ(doc["properties"]["provenance"]["parameters"]["spacing"], 1.5);
  std::set<std::uint64_t> ids;
  int points = 0, lines = 0;
  for (const auto& f : doc["features"]) {
    EXPECT_TRUE(ids.insert(f["properties"]["id"].get<std::uint64_t>()).second);
    if (f["geometry"]["type"] == "Point") {
      ++points;
      EXPECT_EQ(f["properties"]["frame"], "odom");
    } else {
      ++lines;
      EXPECT_EQ(f["geometry"]["type"], "MultiLineString");
      for (const char* k : {"startid", "endid", "metadata"})
        EXPECT_TRUE(f["properties"].contains(k));
    }
  }
  EXPECT_EQ(points, 4);
  EXPECT_EQ(lines, 4);
  const std::string edges = test::read_bytes((*files)[2]);
  EXPECT_EQ(edges.substr(0, edges.find('\n')),
            "id,start_id,end_id,kind,width_m,length_m,blocked,cost_factor");
  EXPECT_NE(edges.find("\n6,2,3,headland,3,1.5,0,1\n"), std::string::npos) << edges;
  EXPECT_NE(edges.find("\n7,3,4,lane,1.25,20,1,1\n"), std::string::npos) << edges;
  EXPECT_NE(edges.find("\n8,4,1,row_end,0.5,1.5,0,2.5\n"), std::string::npos) << edges;
  // Only edited edges carry blocked / cost_factor in their metadata.
  for (const auto& f : doc["features"]) {
    if (!f["properties"].contains("metadata")) continue;
    const json& meta = f["properties"]["metadata"];
    const auto id = f["properties"]["id"].get<int>();
    EXPECT_EQ(meta.contains("blocked"), id == 7) << id;
    EXPECT_EQ(meta.contains("cost_factor"), id == 8) << id;
  }
  EXPECT_NE(test::read_bytes((*files)[1]).find("\n2,0,20\n"), std::string::npos);
}

TEST(GeoJson, ReadsNav2SampleStyleGraphsAndNamesBadFeatures) {
  const std::string dir = test::temp_dir("geojson_nav2");
  const std::string p = dir + "/g.geojson";
  // Edges before nodes, edges without coordinates or metadata, as in Nav2's sample graphs.
  test::write_bytes(p, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "MultiLineString"},
     "properties": {"id": 9, "startid": 0, "endid": 1, "cost": 10.0}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.0, 0.0]},
     "properties": {"id": 0, "frame": "map"}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [1.0, 0.0]},
     "properties": {"id": 1, "frame": "map"}}]})");
  auto g = read_lane_graph_geojson(p);
  ASSERT_TRUE(g.ok()) << g.error();
  EXPECT_EQ(g->node_count(), 2u);
  ASSERT_EQ(g->edges().size(), 1u);
  EXPECT_EQ(g->edges()[0].edge.id, 9u);
  EXPECT_EQ(g->edges()[0].edge.kind, LaneEdgeKind::kLane);

  test::write_bytes(p, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.0, 0.0]},
     "properties": {"id": 0}},
    {"type": "Feature", "geometry": {"type": "MultiLineString"},
     "properties": {"id": 2, "startid": 0, "endid": 5}}]})");
  EXPECT_EQ(read_lane_graph_geojson(p).error(),
            p + ": feature 1: lane graph edge ends at unknown node 5");
  test::write_bytes(p, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.0, 0.0]},
     "properties": {"id": 0}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [1.0, 0.0]},
     "properties": {"id": 0}}]})");
  EXPECT_EQ(read_lane_graph_geojson(p).error(),
            p + ": feature 1: lane graph id 0 is already taken");
  test::write_bytes(p, "{\"type\": ");
  EXPECT_EQ(read_lane_graph_geojson(p).error(), p + ": not valid JSON");
}

TEST(GeoJson, ReadsLinesAndPolygonsForEvaluation) {
  const std::string dir = test::temp_dir("geojson_parts");
  const std::string p = dir + "/ref.geojson";
  test::write_bytes(p, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "lane A"},
     "geometry": {"type": "LineString", "coordinates": [[0, 0], [0, 10, 0.5]]}},
    {"type": "Feature", "properties": {"id": 7},
     "geometry": {"type": "MultiLineString", "coordinates": [[[1, 0], [1, 10]], [[2, 0], [2, 5]]]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]})");
  auto lines = read_geojson_parts(p, "line");
  ASSERT_TRUE(lines.ok()) << lines.error();
  EXPECT_EQ(lines->size(), 3u);
  auto polygons = read_geojson_parts(p, "polygon");
  ASSERT_TRUE(polygons.ok()) << polygons.error();
  ASSERT_EQ(polygons->size(), 1u);
  EXPECT_EQ((*polygons)[0].size(), 3u);  // closing vertex dropped
  auto features = read_geojson_features(p);
  ASSERT_TRUE(features.ok());
  EXPECT_EQ((*features)[0].name, "lane A");
  EXPECT_EQ((*features)[1].name, "7");
  EXPECT_EQ((*features)[2].name, "#2");
  test::write_bytes(p, R"({"type": "Feature", "geometry": {"type": "LineString",
    "coordinates": [[0, "a"]]}})");
  EXPECT_EQ(read_geojson_features(p).error(),
            p + ": feature 0: LineString coordinates are not [x, y] numbers");
}

}  // namespace
}  // namespace agrimap::io
