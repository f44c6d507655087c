#include "pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A 1.3-lap circle in the room, 100 frames per lap.
Pose2 loop_pose(int k) {
  const double a = 2 * M_PI * k / 100.0;
  return {0.5 + std::cos(a - M_PI / 2), 0.3 + std::sin(a - M_PI / 2), a};
}

struct LoopRun {
  LocalSlamState state;
  std::vector<Pose2> truth;  // relative to the first pose
};

// Local SLAM that trusts a drifting odometry (yaw +0.15 deg and 2 % scale per frame): the
// matcher is switched off by huge prior weights, so the drift stays in the local poses.
LoopRun drifting_loop() {
  LocalSlamOptions o;
  o.scans_per_submap = 10;
  o.online_correlative = false;
  o.ceres.translation_weight = 1e6;
  o.ceres.rotation_weight = 1e6;
  std::shared_ptr<const LocalSlamState> state;
  Pose2 odom{};
  LoopRun run;
  const Pose2 origin = loop_pose(0);
  for (int k = 0; k < 130; ++k) {
    if (k > 0) {
      Pose2 d = compose(inverse(loop_pose(k - 1)), loop_pose(k));
      d.x *= 1.02, d.y *= 1.02, d.yaw += 0.15 * kDeg;
      odom = compose(odom, d);
    }
    Odometry m;
    m.stamp = 0.1 * k;
    m.position = {odom.x, odom.y, 0};
    m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(odom.yaw, Eigen::Vector3d::UnitZ()));
    state =
        add_scan(state, testing::scan_of_room(loop_pose(k), 0.1 * k, 360), OdometryTrack({m}), o)
            .state;
    run.truth.push_back(compose(inverse(origin), loop_pose(k)));
  }
  run.state = *state;
  return run;
}

double max_error(const Trajectory& t, const std::vector<Pose2>& truth) {
  double e = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    e = std::max(e, distance(to_pose2(t.poses[k].T_world_body), truth[k]));
  }
  return e;
}

TEST(PoseGraph, LoopClosureReducesTheErrorOfADriftingLoopFivefold) {
  const LoopRun run = drifting_loop();
  pipeline::Context ctx;
  GlobalSlamOptions off;
  off.loop_closure = false;
  const PoseGraphResult local = optimize_pose_graph(run.state, off, ctx);
  EXPECT_EQ(local.loop_closures, 0);
  const double before = max_error(assemble_trajectory(run.state, local), run.truth);
  EXPECT_GT(before, 0.15) << "the loop really drifts";

  GlobalSlamOptions on;
  on.search = {1.0, 25 * kDeg, 0.55};
  on.node_stride = 2;
  const PoseGraphResult global = optimize_pose_graph(run.state, on, ctx);
  EXPECT_GT(global.loop_closures, 0);
  EXPECT_TRUE(global.converged);
  EXPECT_LT(global.final_cost, global.initial_cost);
  const double after = max_error(assemble_trajectory(run.state, global), run.truth);
  std::cout << "loop max error: local " << before << " m, after loop closure " << after << " m (x"
            << before / after << ")\n";
  EXPECT_LT(after * 5.0, before);
  MapOptions submap_model;  // the submaps' update model
  submap_model.hit_probability = 0.55;
  submap_model.miss_probability = 0.49;
  const OccupancyGrid map = assemble_map(run.state, global, submap_model, ctx);
  EXPECT_TRUE(map.valid());
}

}  // namespace
}  // namespace agrimap::afpcp
