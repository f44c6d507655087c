// Issue 19, manual loop closure on real data: Intel (910 keyframes) with the shipped preset and
// automatic loop closure off drifts (APE RMSE 0.37 m, max 0.89 m). An operator who sees where
// the robot came back adds a few closures; the matcher refines each from a rough placement.
// Here the operator is simulated by a documented rule (below), the closures are written into a
// project file as add_constraint edits, and `agrimap-cli run PROJECT` replays them headless:
// the APE must drop. A second test rejects an automatic closure of CSAIL's default run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "carmen_test_run.h"
#include "edit/constraint_edit.h"
#include "edit/edit_json.h"
#include "pipeline/project.h"

namespace agrimap::afpcp {
namespace {

namespace fs = std::filesystem;

// The simulated operator: a node that returns within 1 m of where a submap started at least
// 200 keyframes earlier is a revisit; the first such node, then the next at least 100 nodes
// later, and so on (at most 6). Each scan is placed by eye: the true relative pose put off by
// 0.25 m, -0.15 m and 4 deg, which the matcher's 1 m / 20 deg window must absorb.
std::vector<edit::Edit> operator_closures(const testing::CarmenRun& run) {
  std::map<double, Pose2> truth;  // frame stamp -> corrected pose
  for (const auto& p : run.reference.poses) truth[p.stamp] = to_pose2(p.T_world_body);
  const PoseGraph2D& g = *run.graph;
  std::vector<edit::Edit> out;
  int last = -1000;
  for (std::size_t j = 0; j < g.nodes.size() && out.size() < 6; ++j) {
    if (static_cast<int>(j) < last + 100) continue;
    const auto& node = g.nodes[j];
    for (std::size_t s = 0; s < g.submaps.size(); ++s) {
      const int first = g.find_node(g.submaps[s].stamp);
      if (first < 0 || static_cast<int>(j) - first < 200) continue;
      const Pose2 a = truth.at(g.submaps[s].stamp), b = truth.at(node.stamp);
      if (distance(a, b) > 1.0) continue;
      PoseConstraintEdit e;
      e.node_stamp = node.stamp;
      e.submap_stamp = g.submaps[s].stamp;
      e.guess = compose(compose(inverse(a), b), Pose2{0.25, -0.15, 4.0 * kDegree});
      out.push_back({"loop_closures", e});
      last = static_cast<int>(j);
      break;
    }
  }
  return out;
}

TEST(CarmenManualClosure, AFewOperatorClosuresReplayedHeadlessUndoTheDrift) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const pipeline::ParamValues no_loops = {{"loop_closure", false}};
  const auto before = testing::run_carmen("intel", "carmen-keyframes", no_loops);
  ASSERT_TRUE(before.ok);
  // Measured 0.369 m with the presets before runner-up hypotheses (branch_frames) were in them.
  EXPECT_GT(before.ape.translation.rmse, 0.3);
  const auto edits = operator_closures(before);
  ASSERT_EQ(edits.size(), 6u);

  const fs::path dir = test::scratch_dir("afpcp_manual_closure_test", "intel");
  pipeline::Project p;
  p.inputs = {{test::shared_data("laser2d/carmen/intel-corrected.log.gz"), ""}};
  p.pipeline_id = "cartographer2d_scan";
  p.pipeline_version = 1;
  p.preset = "carmen-keyframes";
  p.parameters = no_loops;
  p.exports = {"trajectory"};
  edit::set_project_edits(p, edits);
  const fs::path project = dir / "intel.agrimap.json";
  ASSERT_TRUE(pipeline::save_project(p, project.string()).ok());
  const std::string cmd = "env -u DISPLAY " + std::string(AGRIMAP_BINARY_DIR) +
                          "/bin/agrimap-cli run -q " + project.string() + " --out " +
                          (dir / "out").string() + " 2>" + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << test::read_bytes(dir / "err.txt");
  auto replayed = read_tum((dir / "out" / "trajectory.tum").string());
  ASSERT_TRUE(replayed.ok()) << replayed.error();
  ASSERT_EQ(replayed->size(), before.reference.size());
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kSE2;
  auto after = eval::compute_ape(before.reference, *replayed, o);
  ASSERT_TRUE(after.ok()) << after.error();
  // Measured: RMSE 0.369 -> 0.146 m, max 0.892 -> 0.501 m with the six closures (their scores
  // 0.65-0.96; placed exactly and not refined: 0.154 m, max 0.546 m).
  EXPECT_LT(after->translation.rmse, 0.5 * before.ape.translation.rmse);
  EXPECT_LT(after->translation.max, 0.7 * before.ape.translation.max);
  const std::string err = test::read_bytes(dir / "err.txt");
  EXPECT_EQ(err.find("does not apply"), std::string::npos) << err;
}

TEST(CarmenManualClosure, ARejectedAutomaticClosureLeavesTheGraphButStaysInTheView) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  // The first automatic closure of CSAIL's default run rejected, in the same session.
  double base_closures = 0;
  const auto runs = testing::run_carmen_session(
      "csail", "carmen-keyframes-0.5deg", {}, [&](const testing::CarmenRun& base) {
        const PoseGraph2D& g = *base.graph;
        EXPECT_FALSE(g.links.empty());
        base_closures = base.metrics.at("global_slam.loop_closures");
        const auto& l = g.links.front();
        PoseConstraintEdit e;
        e.kind = PoseConstraintEdit::Kind::kRemove;
        e.node_stamp = g.nodes[static_cast<std::size_t>(l.node)].stamp;
        e.submap_stamp = g.submaps[static_cast<std::size_t>(l.submap)].stamp;
        return edit::pose_graph_edits_product({{"loop_closures", e}});
      });
  ASSERT_EQ(runs.size(), 2u);
  const auto& run = runs[1];
  ASSERT_TRUE(run.ok);
  EXPECT_EQ(run.metrics.at("global_slam.rejected_loop_closures"), 1.0);
  int rejected = 0;
  for (const auto& k : run.graph->links) rejected += k.rejected ? 1 : 0;
  EXPECT_EQ(rejected, 1);
  EXPECT_EQ(run.metrics.at("global_slam.loop_closures"), base_closures - 1);
  // One closure of many: the map barely moves (CSAIL's RMSE is 0.112 m with all of them).
  EXPECT_LT(run.ape.translation.rmse, 0.13);
}

}  // namespace
}  // namespace agrimap::afpcp
