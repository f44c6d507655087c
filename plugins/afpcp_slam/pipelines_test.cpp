#include "pipelines.h"

#include <gtest/gtest.h>

#include <set>

#include "pipeline/session.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;
using pipeline::ProductList;
using pipeline::RunState;
using pipeline::Session;

TEST(Pipelines, ControlGroupDiffersFromAfpcpOnlyInTheStageParameters) {
  const auto a = make_afpcp_pipeline();
  const auto c = make_cartographer2d_pipeline();
  ASSERT_EQ(a->steps.size(), c->steps.size());
  for (std::size_t i = 0; i < a->steps.size(); ++i) {
    EXPECT_EQ(a->steps[i].id, c->steps[i].id);
    EXPECT_EQ(a->steps[i].inputs, c->steps[i].inputs);
    EXPECT_EQ(a->steps[i].outputs, c->steps[i].outputs);
  }
  ASSERT_EQ(a->inputs.size(), c->inputs.size());
  ASSERT_EQ(a->params.size(), c->params.size());
  const std::set<std::string> stage{"height_filter", "ring_selection", "deskew"};
  std::set<std::string> differing;
  for (std::size_t i = 0; i < a->params.size(); ++i) {
    const auto& pa = a->params[i];
    const auto& pc = c->params[i];
    EXPECT_EQ(pa.key, pc.key);
    EXPECT_EQ(pa.affects, pc.affects) << pa.key;
    EXPECT_FALSE(pa.help.empty()) << pa.key;
    EXPECT_FALSE(pa.affects.empty()) << pa.key;
    if (pipeline::canonical(pa.default_value) != pipeline::canonical(pc.default_value)) {
      differing.insert(pa.key);
    }
  }
  EXPECT_EQ(differing, stage);
  const auto av = a->defaults(), cv = c->defaults();
  EXPECT_EQ(std::get<bool>(av.at("deskew")), true);
  EXPECT_EQ(std::get<bool>(cv.at("deskew")), false);
  EXPECT_EQ(std::get<std::string>(cv.at("ring_selection")), "horizontal");
  EXPECT_DOUBLE_EQ(std::get<double>(av.at("min_height")), 0.5);
  EXPECT_DOUBLE_EQ(std::get<double>(av.at("max_height")), 1.5);
  EXPECT_DOUBLE_EQ(std::get<double>(av.at("range_max")), 15.0);
  EXPECT_EQ(std::get<std::int64_t>(av.at("angular_bins")), 1800);
}

TEST(Pipelines, ScanPipelineSkipsTheCloudStagesAndTheirParameters) {
  const auto s = make_scan_pipeline();
  for (const auto& step : s->steps) {
    EXPECT_TRUE(step.id != "roi" && step.id != "deskew" && step.id != "projection") << step.id;
  }
  EXPECT_EQ(s->find_param("min_height"), nullptr);
  EXPECT_EQ(s->find_param("deskew"), nullptr);
  EXPECT_NE(s->find_param("scans_per_submap"), nullptr);
  EXPECT_EQ(s->inputs.front().type, "LaserScan");
  EXPECT_TRUE(s->inputs[1].optional);
}

TEST(Pipelines, ValidationNamesTheKey) {
  const auto a = make_afpcp_pipeline();
  auto v = a->defaults();
  v["min_height"] = 2.0;
  const auto issues = a->validate(v);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().key, "max_height");
}

Pose2 true_pose(int k) {
  const double t = 0.1 * k;
  return {-1.5 + 0.3 * t, 0.4 * std::sin(0.3 * t), 0.25 * std::sin(0.2 * t)};
}

TEST(Pipelines, ScanPipelineTracksADriftingOdometryInARoom) {
  std::vector<MemoryFrameSource::Frame> frames;
  Pose2 odom{};  // scale 5 % long, and a yaw drift
  const int n = 150;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      Pose2 d = compose(inverse(true_pose(k - 1)), true_pose(k));
      d.x *= 1.05, d.y *= 1.05, d.yaw += 0.003;
      odom = compose(odom, d);
    }
    Odometry o;
    o.stamp = 0.1 * k;
    o.position = {odom.x, odom.y, 0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(odom.yaw, Eigen::Vector3d::UnitZ()));
    ProductList list;
    list.items.push_back(Product::make(o, 0));
    frames.push_back({0.1 * k,
                      {{"scan", Product::make(testing::scan_of_room(true_pose(k), 0.1 * k), 0)},
                       {"odom", Product::make(list, 0)}}});
  }
  Session s(make_scan_pipeline(), std::make_shared<MemoryFrameSource>(frames));
  ASSERT_TRUE(s.set_param("scans_per_submap", std::int64_t{10}).empty());
  const auto out = s.run();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  const auto* t = s.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->size(), static_cast<std::size_t>(n));
  const Pose2 origin = true_pose(0);
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const Pose2 truth = compose(inverse(origin), true_pose(k));
    const Pose2 est = to_pose2(t->poses[static_cast<std::size_t>(k)].T_world_body);
    worst = std::max(worst, distance(truth, est));
  }
  const Pose2 odom_end = odom;
  const Pose2 truth_end = compose(inverse(origin), true_pose(n - 1));
  EXPECT_GT(distance(odom_end, truth_end), 0.2) << "the odometry really drifts";
  EXPECT_LT(worst, 0.05);
  const auto* map = s.products().at("map").get<OccupancyGrid>();
  ASSERT_NE(map, nullptr);
  EXPECT_TRUE(map->valid());
  EXPECT_GT(map->width(), 150);
  // Nav2's trinary reading (map_server: occupied > 0.65, free < 0.196): the room's inside
  // comes out free, its walls occupied. Sampled on a 0.25 m lattice 0.3 m inside the walls,
  // away from the pillars and the diagonal wall; the map frame is the first scan's base frame.
  std::size_t free = 0, inside = 0;
  for (double x = -3.7; x <= 5.7; x += 0.25) {
    for (double y = -2.7; y <= 3.7; y += 0.25) {
      bool near_pillar = false;
      for (const Eigen::Vector2d& c :
           {Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(3, -1.2), Eigen::Vector2d(-2, 2.2)}) {
        near_pillar |= (Eigen::Vector2d(x, y) - c).cwiseAbs().maxCoeff() < 0.5;
      }
      // The diagonal wall piece from (-3.5, -1) to (-1.5, -2.5) and the space behind it.
      const bool near_diagonal = x < -1.2 && y < -0.7;
      if (near_pillar || near_diagonal) continue;
      const Pose2 p = compose(inverse(origin), Pose2{x, y, 0.0});
      const int v = map->value_at({p.x, p.y});
      ++inside;
      free += v >= 0 && v < 19.6 ? 1 : 0;
    }
  }
  EXPECT_GT(static_cast<double>(free) / static_cast<double>(inside), 0.9)
      << free << " of " << inside << " cells inside the room are free";
  const Pose2 wall = compose(inverse(origin), Pose2{6.0 + 0.02, 0.5, 0.0});
  EXPECT_GT(map->value_at({wall.x, wall.y}), 65) << "the east wall is occupied";
}

}  // namespace
}  // namespace agrimap::afpcp
