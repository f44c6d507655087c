// Dijkstra's lane against a hand-computed one; the lane files open in GDAL in the right CRS.
#include "lanes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/context.h"

namespace agrimap::uav {
namespace {

// Nodes A(0,0) B(10,0) C(10,10) D(0,10) E(5,5); edges with straight polylines.
TopoGraph square() {
  TopoGraph g;
  const Eigen::Vector2d p[5] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}};
  for (const auto& q : p) boost::add_vertex(TopoNode{q}, g);
  auto edge = [&](int a, int b, double length) {
    boost::add_edge(a, b, TopoEdge{{p[a], p[b]}, length, 1.0}, g);
  };
  edge(0, 1, 10), edge(1, 2, 10), edge(2, 3, 10), edge(3, 0, 10);
  edge(0, 4, 7.07), edge(4, 2, 7.07);
  return g;
}

TEST(Lanes, DijkstraTakesTheHandComputedShortestPath) {
  // A to C: A-E-C is 14.14 m, A-B-C and A-D-C are 20 m.
  auto lane = shortest_lane(square(), {0.2, -0.1}, {9.9, 10.3});
  ASSERT_TRUE(lane.ok()) << lane.error();
  const Polyline expected = {{0, 0}, {0, 0}, {5, 5}, {5, 5}, {10, 10}, {10, 10}};
  ASSERT_EQ(lane->size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ((*lane)[i], expected[i]) << i;
  // B to D: B-A-D and B-C-D are both 20 m (E has no edge to B or D); either has length 20.
  auto bd = shortest_lane(square(), {10, 0}, {0, 10});
  ASSERT_TRUE(bd.ok());
  double length = 0;
  for (std::size_t i = 1; i < bd->size(); ++i) length += ((*bd)[i] - (*bd)[i - 1]).norm();
  EXPECT_NEAR(length, 20.0, 1e-9);
}

TEST(Lanes, NoPathIsAnError) {
  TopoGraph g;
  boost::add_vertex(TopoNode{{0, 0}}, g);
  boost::add_vertex(TopoNode{{1, 0}}, g);
  boost::add_vertex(TopoNode{{5, 0}}, g);
  boost::add_vertex(TopoNode{{6, 0}}, g);
  boost::add_edge(0, 1, TopoEdge{{{0, 0}, {1, 0}}, 1, 1}, g);
  boost::add_edge(2, 3, TopoEdge{{{5, 0}, {6, 0}}, 1, 1}, g);
  auto r = shortest_lane(g, {0, 0}, {6, 0});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "lanes: no path between the start and the goal");
  EXPECT_EQ(shortest_lane(TopoGraph{}, {0, 0}, {1, 1}).error(),
            "lanes: the lane graph has no edges");
}

std::string run(const std::string& cmd) {
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && std::fgets(buf, sizeof(buf), p)) out += buf;
  if (p) pclose(p);
  return out;
}

TEST(Lanes, FilesOpenInGdalInTheirCrs) {
  const std::string dir = (std::filesystem::temp_directory_path() / "uav_lanes_files").string();
  std::filesystem::create_directories(dir);
  LaneGraph g;
  g.frame_id = "EPSG:25833";
  const auto a = *g.add_node({361400.0, 5815300.0}), b = *g.add_node({361410.0, 5815300.0});
  ASSERT_TRUE(g.add_edge(a, b, LaneEdgeKind::kLane, 1.2).ok());
  GeoReference crs;
  crs.epsg = 25833;
  pipeline::Context ctx;
  auto files =
      make_lane_files(g, {{{361400.0, 5815300.0}, {361410.0, 5815301.0}}}, crs)->write(dir, ctx);
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(files->size(), 5u);
  const std::string info = run("ogrinfo -ro -al -so " + dir + "/lane_graph.geojson");
  EXPECT_NE(info.find("ETRS89 / UTM zone 33N"), std::string::npos) << info;
  EXPECT_NE(info.find("Feature Count: 3"), std::string::npos) << info;  // 2 nodes, 1 edge
  const std::string lanes = run("ogrinfo -ro -al " + dir + "/lanes.geojson");
  EXPECT_NE(lanes.find("LINESTRING (361400 5815300,361410 5815301)"), std::string::npos) << lanes;
  std::ifstream csv(dir + "/lanes.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(), "lane,x,y\n0,361400,5815300\n0,361410,5815301\n");
  // Without a CRS the files say so.
  auto local = make_lane_files(g, {}, std::nullopt)->write(dir, ctx);
  ASSERT_TRUE(local.ok());
  std::ifstream gj(dir + "/lane_graph.geojson");
  std::stringstream t2;
  t2 << gj.rdbuf();
  EXPECT_NE(
      t2.str().find("\"crs_note\": \"no CRS: coordinates are in the cloud's local frame [m]\""),
      std::string::npos);
}

}  // namespace
}  // namespace agrimap::uav
