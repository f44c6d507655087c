// End to end on real data: CARMEN logs through cartographer2d_scan scan-only, against their
// corrected poses (which the pipeline does not read), with the shipped presets the benchmark
// (part (c)) and docs/cli.md use: CSAIL (406 keyframes about 1 m and up to 80 deg apart, 0.5 deg
// beams) and Intel (910 keyframes ~1 m or ~30 deg apart, 1 deg beams; the aim is 0.05 m).
#include <gtest/gtest.h>

#include "eval/trajectory.h"
#include "geometry2d.h"
#include "io/dataset.h"
#include "io/laser_logs/carmen_log.h"
#include "pipeline/session.h"
#include "pipelines.h"
#include "shipped_presets.h"
#include "test_files.h"

namespace agrimap::afpcp {
namespace {

using pipeline::RunState;
using pipeline::Session;

// APE RMSE [m] (SE(2)-aligned) of a run on the log `name` with the shipped preset `preset`
// over the defaults, as `agrimap-cli run --preset` runs it.
double scan_only_ape(const std::string& name, const std::string& preset) {
  const auto params =
      shipped_scan_preset(std::string(AGRIMAP_BINARY_DIR) + "/lib/agrimap/plugins/presets", preset);
  if (!params.ok()) {
    ADD_FAILURE() << params.error();
    return 1e9;
  }
  const std::string log_file = test::shared_data("laser2d/carmen/" + name + "-corrected.log.gz");
  const auto def = make_scan_pipeline();
  auto ds = io::open_dataset(log_file);
  if (!ds.ok()) {
    ADD_FAILURE() << ds.error();
    return 1e9;
  }
  auto src = io::make_frame_source(*ds, *def);
  if (!src.ok()) {
    ADD_FAILURE() << src.error();
    return 1e9;
  }
  Session s(def, *src);
  pipeline::ParamValues v = def->defaults();
  for (const auto& [k, x] : *params) v[k] = x;
  EXPECT_TRUE(s.set_params(v).empty());
  EXPECT_EQ(s.run().state, RunState::kDone);
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  auto log = io::read_carmen_log(log_file);
  if (!est || !log.ok() || est->size() != log->reference.size()) {
    ADD_FAILURE() << "no trajectory, or not one pose per keyframe";
    return 1e9;
  }
  // One pose per keyframe: the k-th against the k-th corrected pose (CSAIL's stamps are
  // unusable, the reader numbers its lines).
  Trajectory ref;
  for (std::size_t k = 0; k < est->size(); ++k) {
    const auto& r = log->reference[k];
    ref.poses.push_back({est->poses[k].stamp, to_isometry(r.pose)});
  }
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kSE2;
  auto e = eval::compute_ape(ref, *est, o);
  EXPECT_TRUE(e.ok()) << e.error();
  return e.ok() ? e->translation.rmse : 1e9;
}

// Measured 0.112 m; without the beam-conflict check scan 325 is matched 1.7 m off, through a
// wall, and the run ends 3.45 m off.
TEST(CarmenScanOnly, CsailMatchesTheCorrectedPosesWithinAFewDecimetres) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  EXPECT_LT(scan_only_ape("csail", "carmen-keyframes-0.5deg"), 0.25);
}

// Measured 0.073 m; with the likelihood field's earlier sigma, 0.05 m, the sparse hits on
// corridor walls seen at glancing angles leave gaps that score nothing, scans are pulled
// back along corridors, and the run ends 1.2 m off.
TEST(CarmenScanOnly, IntelMatchesTheCorrectedPosesWithinTenCentimetres) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  EXPECT_LT(scan_only_ape("intel", "carmen-keyframes"), 0.1);
}

}  // namespace
}  // namespace agrimap::afpcp
