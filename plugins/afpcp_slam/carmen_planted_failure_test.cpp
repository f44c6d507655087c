// Issue 21, "no single wrong match survives": CSAIL (406 keyframes, 0.5 deg beams) with the
// shipped preset and one local match planted wrong (plant_failure_scan: scan 150 moved 0.5 m
// forward and turned 10 deg before local SLAM goes on from it). The wrong match must be
// flagged as doubtful, and re-matching the doubtful nodes, or following the runner-up pose,
// must bring the map back. The planted pose scores far below its neighbours, so the presets'
// keep_out_score keeps the scan out of the submaps first; the first two tests turn that off to
// test their mechanism alone, the third runs the presets as shipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "carmen_test_run.h"

namespace agrimap::afpcp {
namespace {

constexpr int kPlanted = 150;

bool has_line(const std::vector<std::string>& lines, const std::string& head) {
  for (const auto& l : lines) {
    if (l.rfind(head, 0) == 0) return true;
  }
  return false;
}

bool names_stretch_from(const std::vector<std::string>& warnings, int node) {
  return has_line(warnings, "doubtful trajectory: nodes " + std::to_string(node) + "-");
}

TEST(CarmenPlantedFailure, IsFlaggedAndReMatchingRecoversTheMap) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto run = testing::run_carmen(
      "csail", "carmen-keyframes-0.5deg",
      {{"plant_failure_scan", std::int64_t{kPlanted}},
       {"rematch_doubtful", true},
       {"keep_out_score", 0.0},
       {"branch_frames", std::int64_t{0}}});  // re-matching alone: the presets follow runner-ups
  ASSERT_TRUE(run.ok);
  ASSERT_GT(run.state->nodes.size(), static_cast<std::size_t>(kPlanted));
  // Flagged: measured margin -0.585 (a pose outside 0.3 m / 10 deg scores that much more) and
  // 76 % of its beams through walls; the Log and the report name the stretch nodes 150-155.
  const MatchQuality& q = run.state->nodes[kPlanted].quality;
  EXPECT_LT(q.margin, -0.3);
  EXPECT_GT(q.conflict_share, 0.4);
  EXPECT_TRUE(names_stretch_from(run.warnings, kPlanted));
  EXPECT_GE(run.metrics.at("global_slam.rematched_nodes"), 1.0);
  // Recovered: without the planted failure CSAIL ends at APE RMSE 0.112 m, max 0.304 m, the
  // node's own error 0.120 m; planted and not re-matched RMSE 0.104 m but max 0.593 m, the node
  // 0.477 m off (local SLAM found its way back at the next scan; the node stayed where it was
  // put). Measured with re-matching (13 doubtful nodes moved): RMSE 0.097 m, max 0.231 m, the
  // planted node 0.104 m off.
  EXPECT_LT(run.ape.translation.rmse, 0.13);
  EXPECT_LT(run.ape.translation.max, 0.35);
  EXPECT_LT(run.ape.translation_errors.at(kPlanted), 0.2);
}

// The other mechanism: local SLAM follows the planted match's runner-up pose as a second
// hypothesis (branch_frames) and takes it, so the node itself is put right, not only mended
// after the fact. Re-matching is off here.
TEST(CarmenPlantedFailure, TheRunnerUpHypothesisIsTakenAndTheNodePutRight) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto run = testing::run_carmen("csail", "carmen-keyframes-0.5deg",
                                       {{"plant_failure_scan", std::int64_t{kPlanted}},
                                        {"branch_frames", std::int64_t{10}},
                                        {"keep_out_score", 0.0}});
  ASSERT_TRUE(run.ok);
  EXPECT_GE(run.metrics.at("global_slam.runner_ups_taken"), 1.0);
  EXPECT_TRUE(has_line(run.warnings, "the runner-up pose of frame " + std::to_string(kPlanted)));
  // Measured (gain over the first match 0.372 in the scores of the 10 frames after it): RMSE
  // 0.100 m, max 0.217 m, the planted node 0.152 m off; the first match kept at every other
  // doubtful frame of the log.
  EXPECT_LT(run.ape.translation.rmse, 0.13);
  EXPECT_LT(run.ape.translation.max, 0.35);
  EXPECT_LT(run.ape.translation_errors.at(kPlanted), 0.2);
}

// The presets as shipped: the planted scan (score far under the recent median, doubtful) is kept
// out of the submaps, so the frames after it match a clean map and the runner-up does not win;
// the map holds, and the planted node's own pose is what stays wrong (a known limit: the node
// keeps its wrong match; re-estimating a kept-out node is not built).
TEST(CarmenPlantedFailure, WithThePresetsThePlantedScanIsKeptOutOfTheMap) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto run = testing::run_carmen("csail", "carmen-keyframes-0.5deg",
                                       {{"plant_failure_scan", std::int64_t{kPlanted}}});
  ASSERT_TRUE(run.ok);
  ASSERT_GT(run.state->nodes.size(), static_cast<std::size_t>(kPlanted));
  EXPECT_TRUE(run.state->nodes[kPlanted].kept_out);
  EXPECT_TRUE(has_line(run.warnings, "scan at "));
  EXPECT_LT(run.ape.translation.rmse, 0.13);
  double worst_other = 0.0;
  for (std::size_t k = 0; k < run.ape.translation_errors.size(); ++k) {
    if (k != static_cast<std::size_t>(kPlanted))
      worst_other = std::max(worst_other, run.ape.translation_errors[k]);
  }
  EXPECT_LT(worst_other, 0.35);
  EXPECT_GT(run.ape.translation_errors.at(kPlanted), 0.4);
}

}  // namespace
}  // namespace agrimap::afpcp
