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

// Measured 0.090 m with the presets chosen leave-one-out (0.073 m before them: loops scored on
// the likelihood field help four other logs and cost Intel this much); with the likelihood
// field's earlier sigma, 0.05 m, the sparse hits on corridor walls seen at glancing angles
// leave gaps that score nothing, scans are pulled back along corridors, and the run ends
// 1.2 m off.
TEST(CarmenScanOnly, IntelMatchesTheCorrectedPosesWithinTenCentimetres) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  EXPECT_LT(scan_only_ape("intel", "carmen-keyframes"), 0.1);
}

}  // namespace
}  // namespace agrimap::afpcp
