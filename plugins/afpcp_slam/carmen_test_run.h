// Test helper: one CARMEN log of the shared data through cartographer2d_scan with a shipped
// preset (as `agrimap-cli run --preset` runs it), against the log's corrected poses.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "geometry2d.h"
#include "io/dataset.h"
#include "io/laser_logs/carmen_log.h"
#include "pipeline/session.h"
#include "pipelines.h"
#include "shipped_presets.h"
#include "test_files.h"

namespace agrimap::afpcp::testing {

struct CarmenRun {
  bool ok = false;
  eval::ApeResult ape;                    // SE(2)-aligned, one pose per keyframe [m]
  LocalSlamStatePtr state;                // local SLAM's nodes with their match quality
  std::vector<std::string> warnings;      // the run's Log warnings
  std::map<std::string, double> metrics;  // report.json's
};

// Runs the log `name` (laser2d/carmen/<name>-corrected.log.gz) with the shipped preset
// `preset` and `overrides` over it; failures are gtest failures and ok = false.
inline CarmenRun run_carmen(const std::string& name, const std::string& preset,
                            const pipeline::ParamValues& overrides = {}) {
  CarmenRun out;
  const auto params = shipped_scan_preset(
      std::string(AGRIMAP_BINARY_DIR) + "/lib/agrimap/plugins/presets", preset, overrides);
  const std::string log_file = test::shared_data("laser2d/carmen/" + name + "-corrected.log.gz");
  const auto def = make_scan_pipeline();
  auto ds = io::open_dataset(log_file);
  if (!params.ok() || !ds.ok()) {
    ADD_FAILURE() << (params.ok() ? ds.error() : params.error());
    return out;
  }
  auto src = io::make_frame_source(*ds, *def);
  if (!src.ok()) {
    ADD_FAILURE() << src.error();
    return out;
  }
  pipeline::Session s(def, *src);
  pipeline::ParamValues v = def->defaults();
  for (const auto& [k, x] : *params) v[k] = x;
  EXPECT_TRUE(s.set_params(v).empty());
  EXPECT_EQ(s.run().state, pipeline::RunState::kDone);
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  const auto* state = s.products().at("local_state").get<LocalSlamStatePtr>();
  auto log = io::read_carmen_log(log_file);
  if (!est || !state || !log.ok() || est->size() != log->reference.size()) {
    ADD_FAILURE() << "no trajectory, or not one pose per keyframe";
    return out;
  }
  // One pose per keyframe: the k-th against the k-th corrected pose (CSAIL's stamps are
  // unusable, the reader numbers its lines).
  Trajectory ref;
  for (std::size_t k = 0; k < est->size(); ++k) {
    ref.poses.push_back({est->poses[k].stamp, to_isometry(log->reference[k].pose)});
  }
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kSE2;
  auto e = eval::compute_ape(ref, *est, o);
  if (!e.ok()) {
    ADD_FAILURE() << e.error();
    return out;
  }
  out.ok = true;
  out.ape = *e;
  out.state = *state;
  for (const auto& w : s.context().warnings()) out.warnings.push_back(w.message);
  out.metrics = s.context().metrics();
  return out;
}

}  // namespace agrimap::afpcp::testing
