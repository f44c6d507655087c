// End to end on real data: CARMEN logs through cartographer2d_scan scan-only, against their
// corrected poses (which the pipeline does not read), with the shipped presets the benchmark
// (part (c)) and docs/cli.md use: CSAIL (406 keyframes about 1 m and up to 80 deg apart, 0.5 deg
// beams) and Intel (910 keyframes ~1 m or ~30 deg apart, 1 deg beams; the aim is 0.05 m).
#include <gtest/gtest.h>

#include "carmen_test_run.h"

namespace agrimap::afpcp {
namespace {

// APE RMSE [m] (SE(2)-aligned) of a run on the log `name` with the shipped preset `preset`.
double scan_only_ape(const std::string& name, const std::string& preset) {
  const auto run = testing::run_carmen(name, preset);
  return run.ok ? run.ape.translation.rmse : 1e9;
}

// Measured 0.116 m with the presets chosen leave-one-out (0.112 m before them); without the
// beam-conflict check scan 325 is matched 1.7 m off, through a wall, and the run ends 3.45 m
// off.
TEST(CarmenScanOnly, CsailMatchesTheCorrectedPosesWithinAFewDecimetres) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  EXPECT_LT(scan_only_ape("csail", "carmen-keyframes-0.5deg"), 0.25);
}

// Measured 0.088 m with the presets chosen leave-one-out (0.073 m before them: loops scored on
// the likelihood field help four other logs and cost Intel this much); with the likelihood
// field's earlier sigma, 0.05 m, the sparse hits on corridor walls seen at glancing angles
// leave gaps that score nothing, scans are pulled back along corridors, and the run ends
// 1.2 m off.
TEST(CarmenScanOnly, IntelMatchesTheCorrectedPosesWithinTenCentimetres) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  EXPECT_LT(scan_only_ape("intel", "carmen-keyframes"), 0.1);
}

// Edmonton (340 keyframes, 1 deg beams): three scans fit nowhere (scores 0.41-0.50 against a
// recent median of ~0.85, doubtful). Inserted, node 239's scan put a corridor into the submap
// 8.3 deg off, the next scans inherited it and the run ended at 1.665 m; kept out of the
// submaps (keep_out_score 0.6 in the preset), 0.423 m.
TEST(CarmenScanOnly, EdmontonsMisfitScansAreKeptOutOfTheSubmaps) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto run = testing::run_carmen("edmonton", "carmen-keyframes");
  ASSERT_TRUE(run.ok);
  EXPECT_LT(run.ape.translation.rmse, 0.6);
  EXPECT_EQ(run.metrics.at("global_slam.kept_out_nodes"), 3.0);
  int named = 0;
  for (const auto& w : run.warnings) {
    named += w.rfind(
                 "scan at 515.913 s: doubtful match scoring 0.441, under 0.60 of the last "
                 "nodes' median 0.875: the scan is kept out of the submaps",
                 0) == 0;
  }
  EXPECT_EQ(named, 1);
  ASSERT_GT(run.state->nodes.size(), 239u);
  EXPECT_TRUE(run.state->nodes[239].kept_out);
  EXPECT_FALSE(run.state->nodes[240].kept_out);
}

}  // namespace
}  // namespace agrimap::afpcp
