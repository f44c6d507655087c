// LaneGraph: stable ids shared by nodes and edges, errors naming the id, deterministic order.
#include "model/lane_graph.h"

#include <gtest/gtest.h>

namespace agrimap {
namespace {

TEST(LaneGraph, IdsAreUniqueAcrossNodesAndEdges) {
  LaneGraph g;
  const auto a = g.add_node({0, 0});
  const auto b = g.add_node({3, 4});
  ASSERT_TRUE(a.ok() && b.ok());
  const auto e = g.add_edge(*a, *b, LaneEdgeKind::kHeadland, 1.5);
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(*a, 1u);
  EXPECT_EQ(*b, 2u);
  EXPECT_EQ(*e, 3u);
  const auto edges = g.edges();
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_DOUBLE_EQ(g.length(edges[0]), 5.0);
  EXPECT_EQ(edges[0].edge.kind, LaneEdgeKind::kHeadland);
  EXPECT_EQ(g.add_node({1, 1}, 3).error(), "lane graph id 3 is already taken");
  EXPECT_EQ(g.add_edge(*a, 99, LaneEdgeKind::kLane, 1.0).error(),
            "lane graph edge ends at unknown node 99");
  EXPECT_FALSE(g.add_edge(*a, *b, LaneEdgeKind::kLane, -1.0).ok());
  // An explicit id moves the counter past it.
  ASSERT_TRUE(g.add_node({2, 2}, 40).ok());
  EXPECT_EQ(*g.add_node({2, 3}), 41u);
}

TEST(LaneGraph, CopiesCompareEqualAndKindsParse) {
  LaneGraph g;
  const auto a = *g.add_node({0, 0}, 10);
  const auto b = *g.add_node({0, 20}, 11);
  ASSERT_TRUE(g.add_edge(a, b, LaneEdgeKind::kLane, 2.0, 30).ok());
  ASSERT_TRUE(g.add_edge(b, a, LaneEdgeKind::kRowEnd, 2.0, 20).ok());
  LaneGraph copy = g;
  EXPECT_TRUE(copy == g);
  EXPECT_EQ(g.edges()[0].edge.id, 20u);  // sorted by id
  ASSERT_TRUE(copy.add_node({1, 1}).ok());
  EXPECT_FALSE(copy == g);
  EXPECT_EQ(parse_lane_edge_kind("row_end"), LaneEdgeKind::kRowEnd);
  EXPECT_FALSE(parse_lane_edge_kind("road").has_value());
}

}  // namespace
}  // namespace agrimap
