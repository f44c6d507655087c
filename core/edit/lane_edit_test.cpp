#include "edit/lane_edit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "edit/apply_edits.h"
#include "edit/edit_json.h"
#include "edit/edit_stack.h"
#include "edit/lane_plan.h"
#include "edit/lane_snap.h"

namespace agrimap::edit {
namespace {

using V = Eigen::Vector2d;

// A ladder, both directions of each rung and rail: A(0,0) - B(10,0) along the top,
// C(0,5) - D(10,5) along the bottom, A - C and B - D across. `first_id` and `reversed`
// renumber it and change the insertion order (a re-run that numbers the graph anew).
LaneGraph ladder(std::uint64_t first_id = 1, bool reversed = false) {
  std::vector<V> pos = {{0, 0}, {10, 0}, {0, 5}, {10, 5}};
  std::vector<std::pair<int, int>> links = {{0, 1}, {2, 3}, {0, 2}, {1, 3}};
  std::vector<int> order = {0, 1, 2, 3};
  if (reversed) order = {3, 2, 1, 0};
  LaneGraph g;
  std::uint64_t ids[4];
  for (int i : order) ids[i] = *g.add_node(pos[i], first_id + 10 * i);
  for (const auto& [a, b] : links) {
    (void)g.add_edge(ids[a], ids[b], LaneEdgeKind::kLane, 1.0);
    (void)g.add_edge(ids[b], ids[a], LaneEdgeKind::kLane, 1.0);
  }
  return g;
}

// The run's products: the graph and its one lane, A to B.
pipeline::ProductMap products(const LaneGraph& g) {
  pipeline::ProductMap m;
  m["lane_graph"] = pipeline::Product::make(g, 7);
  LaneGraph lane;
  (void)lane.add_edge(*lane.add_node({0, 0}), *lane.add_node({10, 0}), LaneEdgeKind::kLane, 0.0);
  m[kLanesProduct] = pipeline::Product::make(lane, 8);
  return m;
}

Edit lane(LaneOp op) { return {"lane_graph", LaneEdit{std::move(op), kLaneTolerance}}; }

// The re-planned lane's vertices after `edits`.
std::vector<V> replanned(const LaneGraph& g, const std::vector<Edit>& edits,
                         std::vector<EditOutcome>* outcomes = nullptr) {
  auto m = products(g);
  auto o = apply_edits(m, edits);
  if (outcomes) *outcomes = o;
  const auto& lanes = *m.at(kLanesProduct).get<LaneGraph>();
  std::vector<V> out;
  for (const auto& n : lanes.nodes()) out.push_back(n.position);
  return out;
}

TEST(LaneRoute, ShortestIsTheTopRail) {
  auto r = plan_lane_route(ladder(), {0.1, 0.1}, {9.9, -0.1});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->polyline, (std::vector<V>{{0, 0}, {10, 0}}));
  EXPECT_DOUBLE_EQ(r->length, 10.0);
  EXPECT_DOUBLE_EQ(r->cost, 10.0);
}

TEST(LaneEdit, ABlockedEdgeReroutes) {
  std::vector<EditOutcome> o;
  const auto path = replanned(ladder(), {lane(LaneBlockEdge{{0, 0}, {10, 0}, true})}, &o);
  ASSERT_TRUE(o[0].applied) << o[0].problem;
  EXPECT_EQ(o[0].changed, 2u);  // both directions
  EXPECT_EQ(outcome_message(o[0]),
            "edit 1 (lane_block_edge on 'lane_graph'): 2 nodes and edges changed");
  EXPECT_EQ(path, (std::vector<V>{{0, 0}, {0, 5}, {10, 5}, {10, 0}}));
  // Reopened, the top rail is back.
  EXPECT_EQ(replanned(ladder(), {lane(LaneBlockEdge{{0, 0}, {10, 0}, true}),
                                 lane(LaneBlockEdge{{0, 0}, {10, 0}, false})}),
            (std::vector<V>{{0, 0}, {10, 0}}));
}

TEST(LaneEdit, ACostFactorChangesTheRoute) {
  // 1.5 x 10 m = 15 m < the 20 m detour: kept; 2.5 x 10 m = 25 m: the detour wins.
  EXPECT_EQ(replanned(ladder(), {lane(LaneEdgeCost{{0, 0}, {10, 0}, 1.5})}),
            (std::vector<V>{{0, 0}, {10, 0}}));
  EXPECT_EQ(replanned(ladder(), {lane(LaneEdgeCost{{0, 0}, {10, 0}, 2.5})}),
            (std::vector<V>{{0, 0}, {0, 5}, {10, 5}, {10, 0}}));
  auto m = products(ladder());
  (void)apply_edits(m, {lane(LaneEdgeCost{{0, 0}, {10, 0}, 2.5})});
  for (const auto& e : m.at("lane_graph").get<LaneGraph>()->edges()) {
    const bool top = e.start_id + e.end_id == 1 + 11;
    EXPECT_DOUBLE_EQ(e.edge.cost_factor, top ? 2.5 : 1.0) << e.edge.id;
  }
}

TEST(LaneEdit, ARenumberedGraphStillMatches) {
  const std::vector<Edit> edits = {lane(LaneMoveNode{{0, 5}, {0.0, 6.0}}),
                                   lane(LaneBlockEdge{{0.1, -0.1}, {10, 0.2}, true})};
  const auto a = replanned(ladder(1, false), edits);
  const auto b = replanned(ladder(500, true), edits);
  EXPECT_EQ(a, (std::vector<V>{{0, 0}, {0, 6}, {10, 5}, {10, 0}}));
  EXPECT_EQ(a, b);
}

TEST(LaneEdit, AVanishedNodeIsReported) {
  std::vector<EditOutcome> o;
  const auto path = replanned(
      ladder(),
      {lane(LaneMoveNode{{50, 50}, {51, 51}}), lane(LaneBlockEdge{{0, 0}, {10, 0}, true})}, &o);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_FALSE(o[0].applied);
  EXPECT_EQ(o[0].problem, "no lane-graph node within 0.300000 m of (50.00, 50.00)");
  EXPECT_TRUE(o[1].applied);  // the edits after it still apply
  EXPECT_EQ(path.size(), 4u);
  o.clear();
  (void)replanned(ladder(), {lane(LaneDeleteEdge{{0, 0}, {10, 5}})}, &o);
  EXPECT_EQ(o[0].problem, "no lane-graph edge between (0.00, 0.00) and (10.00, 5.00)");
}

TEST(LaneEdit, NodesAndEdges) {
  LaneParts p = to_parts(ladder());
  ASSERT_EQ(*apply_lane_edit({LaneSplitEdge{{0, 0}, {10, 0}, {5, -2}}}, p), 5u);
  ASSERT_EQ(*apply_lane_edit({LaneAddNode{{5, 9}}}, p), 1u);
  EXPECT_FALSE(apply_lane_edit({LaneAddNode{{5, 9.1}}}, p).ok());  // already one there
  ASSERT_EQ(*apply_lane_edit({LaneAddEdge{{5, 9}, {0, 5}}}, p), 2u);
  EXPECT_FALSE(apply_lane_edit({LaneAddEdge{{5, 9}, {0, 5}}}, p).ok());
  auto g = to_graph(p);
  ASSERT_TRUE(g.ok()) << g.error();
  EXPECT_EQ(g->node_count(), 6u);
  EXPECT_EQ(g->edge_count(), 12u);
  auto r = plan_lane_route(*g, {0, 0}, {10, 0});
  EXPECT_EQ(r->polyline, (std::vector<V>{{0, 0}, {5, -2}, {10, 0}}));
  ASSERT_EQ(*apply_lane_edit({LaneDeleteNode{{5, -2}}}, p), 5u);  // the node and 4 edges
  ASSERT_EQ(*apply_lane_edit({LaneDeleteEdge{{0, 5}, {10, 5}}}, p), 2u);
  r = plan_lane_route(*to_graph(p), {0, 0}, {10, 0});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "lanes: no open route between the start and the goal");
}

TEST(LaneEdit, RoutePointsReplaceTheRunsLanes) {
  const auto path = replanned(ladder(), {lane(LaneRoutePoints{{0, 4.9}, {10.2, 5}}),
                                         lane(LaneRoutePoints{{0, 0}, {0, 5}})});
  EXPECT_EQ(path, (std::vector<V>{{0, 5}, {10, 5}, {0, 0}, {0, 5}}));
}

TEST(LaneEdit, JsonRoundTrip) {
  const std::vector<LaneOp> ops = {LaneMoveNode{{1.25, 2}, {3, 4}},
                                   LaneAddNode{{1, 2}},
                                   LaneDeleteNode{{1, 2}},
                                   LaneAddEdge{{1, 2}, {3, 4}, LaneEdgeKind::kHeadland, 1.5, true},
                                   LaneDeleteEdge{{1, 2}, {3, 4}},
                                   LaneSplitEdge{{1, 2}, {3, 4}, {2, 3}},
                                   LaneBlockEdge{{1, 2}, {3, 4}, false},
                                   LaneEdgeCost{{1, 2}, {3, 4}, 2.75},
                                   LaneRoutePoints{{1, 2}, {3, 4.1}}};
  for (const auto& op : ops) {
    const Edit e{"lane_graph", LaneEdit{op, 0.5}};
    const std::string text = edit_to_text(e);
    auto back = parse_edit(text, "p.json: edits[0]: ");
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(edit_to_text(*back), text);
    EXPECT_STREQ(kind_name(back->op), lane_kind_name(op));
  }
  EXPECT_EQ(edit_to_text({"g", LaneEdit{LaneEdgeCost{{1, 2}, {3, 4}, 2.75}, 0.5}}),
            R"({"factor":2.75,"from":[1.0,2.0],"kind":"lane_edge_cost","product":"g",)"
            R"("to":[3.0,4.0],"tolerance":0.5})");
  auto bad = parse_edit(R"({"kind":"lane_edge_cost","product":"g","from":[0,0],"to":[1,1],)"
                        R"("factor":0})",
                        "p.json: edits[3]: ");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "p.json: edits[3]: 'factor' must be > 0.0 (is 0)");
  bad = parse_edit(R"({"kind":"lane_move_node","product":"g","at":[0,0]})", "e: ");
  EXPECT_EQ(bad.error(), "e: missing 'to'");
  bad = parse_edit(R"({"kind":"lane_block_edge","product":"g","from":[0,0],"to":[1,1],)"
                   R"("blocked":true,"width":2})",
                   "e: ");
  EXPECT_EQ(bad.error(), "e: unknown key 'width'");
}

TEST(LaneEdit, UndoAndRedoOnTheStack) {
  EditStack s;
  (void)s.rebase(products(ladder()));
  EXPECT_EQ(s.lane_plan("lane_graph"), nullptr);
  ASSERT_TRUE(s.push(lane(LaneBlockEdge{{0, 0}, {10, 0}, true})).ok());
  ASSERT_NE(s.lane_plan("lane_graph"), nullptr);
  EXPECT_EQ(s.lane_plan("lane_graph")->routes.at(0).polyline.size(), 4u);
  auto bad = s.push(lane(LaneMoveNode{{40, 40}, {0, 0}}));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(s.done(), 1u);
  EXPECT_EQ(s.lane_plan("lane_graph")->routes.at(0).polyline.size(), 4u);
  ASSERT_TRUE(s.push(lane(LaneMoveNode{{0, 5}, {0, 7}})).ok());
  EXPECT_DOUBLE_EQ(s.lane_plan("lane_graph")->routes.at(0).length,
                   7.0 + std::hypot(10.0, 2.0) + 5.0);  // A, C moved to (0, 7), D, B
  EXPECT_TRUE(s.undo());
  EXPECT_DOUBLE_EQ(s.lane_plan("lane_graph")->routes.at(0).length, 20.0);
  EXPECT_TRUE(s.undo());
  EXPECT_EQ(s.lane_plan("lane_graph"), nullptr);
  EXPECT_TRUE(s.redo());
  EXPECT_DOUBLE_EQ(s.lane_plan("lane_graph")->routes.at(0).length, 20.0);
  // A re-run that renumbers the graph: the edits find their nodes again.
  auto o = s.rebase(products(ladder(900, true)));
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].applied) << o[0].problem;
  EXPECT_DOUBLE_EQ(s.lane_plan("lane_graph")->routes.at(0).length, 20.0);
}

TEST(LaneSnap, ToTheMiddleOfTheFreeBand) {
  // 2 m x 2 m of 0.1 m cells, free only for 0.5 <= x < 1.5: the ridge is at x = 1.0.
  GridGeometry geo;
  geo.width = geo.height = 20;
  geo.resolution = 0.1;
  OccupancyGrid map = OccupancyGrid::make(geo, 100);
  for (int y = 0; y < 20; ++y) {
    for (int x = 5; x < 15; ++x) map.at(x, y) = 0;
  }
  auto s = snap_to_ridge(map, {0.7, 1.02}, 0.5);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 0.95, 1e-9);  // 0.95 and 1.05 tie (5 cells clear): the nearer
  EXPECT_NEAR(s->y(), 1.05, 1e-9);
  // Out of reach of the band's middle: the clearest cell within the radius.
  s = snap_to_ridge(map, {0.3, 1.02}, 0.3);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 0.55, 1e-9);
  EXPECT_FALSE(snap_to_ridge(map, {0.1, 1.0}, 0.2).has_value());  // no free cell in reach
}

}  // namespace
}  // namespace agrimap::edit
