// The ridge of the distance field is the medial axis; pruning removes planted spurs and narrow
// passages and keeps the lanes.
#include "topology.h"

#include <gtest/gtest.h>

namespace agrimap::uav {
namespace {

// A map of `w` x `h` m at 0.1 m, all occupied; free() carves boxes [m] out of it.
struct Map {
  OccupancyGrid grid;
  Map(double w, double h) {
    GridGeometry g;
    g.resolution = 0.1;
    g.width = static_cast<int>(std::lround(w / 0.1));
    g.height = static_cast<int>(std::lround(h / 0.1));
    grid = OccupancyGrid::make(g, 100);
  }
  Map& set(double x0, double y0, double x1, double y1, std::int8_t v) {
    for (int cy = 0; cy < grid.height(); ++cy) {
      for (int cx = 0; cx < grid.width(); ++cx) {
        const Eigen::Vector2d c = grid.geometry.cell_centre(cx, cy);
        if (c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1) grid.at(cx, cy) = v;
      }
    }
    return *this;
  }
};

double total_length(const TopoGraph& g) {
  double n = 0;
  for (auto e : boost::make_iterator_range(boost::edges(g))) n += g[e].length;
  return n;
}

TEST(Topology, RidgeOfARectangleWithAnObstacleIsItsMedialAxis) {
  Map m(22, 8);
  m.set(1, 1, 21, 7, 0).set(10, 3, 12, 5, 100);  // free 20 x 6 m, a 2 x 2 m block inside
  const auto skel = free_space_skeleton(m.grid);
  int checked = 0;
  for (int cy = 0; cy < m.grid.height(); ++cy) {
    for (int cx = 0; cx < m.grid.width(); ++cx) {
      if (!skel[m.grid.geometry.index(cx, cy)]) continue;
      const Eigen::Vector2d c = m.grid.geometry.cell_centre(cx, cy);
      if ((c.x() > 4.5 && c.x() < 7.0) || (c.x() > 15.0 && c.x() < 17.5)) {
        EXPECT_NEAR(c.y(), 4.0, 0.1) << c.transpose();  // half way between the long walls
        ++checked;
      }
      if (c.x() > 10.5 && c.x() < 11.5) {  // beside the block: half way to the walls
        EXPECT_NEAR(std::abs(c.y() - 4.0), 2.0, 0.1) << c.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Topology, PruningRemovesPlantedSpursAndKeepsTheLanes) {
  Map m(24, 12);
  m.set(2, 5, 22, 6.5, 0);      // a 20 m lane, 1.5 m wide
  m.set(8, 6.4, 8.6, 7.6, 0);   // a 1.2 m notch: a spur shorter than 2 m
  m.set(15, 6.4, 16.2, 11, 0);  // a 4.5 m branch: kept
  TopologyOptions keep_all;
  keep_all.min_end_length = 0.0;
  keep_all.min_width = 0.0;
  auto raw = compute_topology(m.grid, keep_all);
  ASSERT_TRUE(raw.ok()) << raw.error();
  auto t = compute_topology(m.grid, TopologyOptions{});
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_GT(boost::num_edges(raw->graph), boost::num_edges(t->graph));
  EXPECT_GE(t->pruned_ends, 1u);
  // Left: the lane in three pieces (split where the spur was and where the branch meets it)
  // and the branch; no spur at the notch.
  EXPECT_EQ(boost::num_edges(raw->graph), 5u);
  EXPECT_EQ(boost::num_edges(t->graph), 4u);
  EXPECT_NEAR(total_length(t->graph), 19.0 - 1.5 + 4.0, 1.5);
  for (auto v : boost::make_iterator_range(boost::vertices(t->graph))) {
    EXPECT_FALSE(std::abs(t->graph[v].position.x() - 8.3) < 0.5 && t->graph[v].position.y() > 6.2)
        << "spur end left at " << t->graph[v].position.transpose();
  }
}

TEST(Topology, NarrowPassagesArePruned) {
  Map m(24, 6);
  m.set(1, 1, 10, 4, 0).set(13, 1, 23, 4, 0).set(9, 2.35, 14, 2.65, 0);  // 0.3 m neck
  auto t = compute_topology(m.grid, TopologyOptions{});
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_GE(t->pruned_narrow, 1u);
  for (auto e : boost::make_iterator_range(boost::edges(t->graph))) {
    EXPECT_GE(t->graph[e].width, 0.5);
  }
}

TEST(Topology, NoFreeSpaceIsAnError) {
  Map m(5, 5);
  auto t = compute_topology(m.grid, TopologyOptions{});
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error(), "topology: the structure map has no free space to route in");
}

}  // namespace
}  // namespace agrimap::uav
