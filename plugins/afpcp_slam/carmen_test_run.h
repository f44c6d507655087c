// Test helper: one CARMEN log of the shared data through cartographer2d_scan with a shipped
// preset (as `agrimap-cli run --preset` runs it), against the log's corrected poses.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "geometry2d.h"
#include "io/dataset.h"
#include "io/laser_logs/carmen_log.h"
#include "model/pose_graph_2d.h"
#include "pipeline/session.h"
#include "pipelines.h"
#include "shipped_presets.h"
#include "test_files.h"

namespace agrimap::afpcp::testing {

struct CarmenRun {
  bool ok = false;
  eval::ApeResult ape;                       // SE(2)-aligned, one pose per keyframe [m]
  LocalSlamStatePtr state;                   // local SLAM's nodes with their match quality
  std::vector<std::string> warnings;         // the run's Log warnings
  std::map<std::string, double> metrics;     // report.json's
  std::shared_ptr<const PoseGraph2D> graph;  // global SLAM's loop_closures
  Trajectory reference, estimate;            // one pose per frame, the frame's stamp
};

// What a finished session gives, measured against the log's corrected poses.
inline CarmenRun measure_carmen(pipeline::Session& s, const std::string& log_file) {
  CarmenRun out;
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
  out.graph = s.products().at("loop_closures").shared<PoseGraph2D>();
  out.reference = ref;
  out.estimate = *est;
  return out;
}

// Runs the log `name` (laser2d/carmen/<name>-corrected.log.gz) with the shipped preset
// `preset` and `overrides` over it; failures are gtest failures and ok = false. With
// `then`, the pose-graph corrections it makes from the first run are set as the session's
// input and the session re-run (local SLAM from the cache): both runs are returned.
inline std::vector<CarmenRun> run_carmen_session(
    const std::string& name, const std::string& preset, const pipeline::ParamValues& overrides,
    const std::function<pipeline::Product(const CarmenRun&)>& then) {
  const auto params = shipped_scan_preset(
      std::string(AGRIMAP_BINARY_DIR) + "/lib/agrimap/plugins/presets", preset, overrides);
  const std::string log_file = test::shared_data("laser2d/carmen/" + name + "-corrected.log.gz");
  const auto def = make_scan_pipeline();
  auto ds = io::open_dataset(log_file);
  if (!params.ok() || !ds.ok()) {
    ADD_FAILURE() << (params.ok() ? ds.error() : params.error());
    return {CarmenRun{}};
  }
  auto src = io::make_frame_source(*ds, *def);
  if (!src.ok()) {
    ADD_FAILURE() << src.error();
    return {CarmenRun{}};
  }
  pipeline::Session s(def, *src);
  pipeline::ParamValues v = def->defaults();
  for (const auto& [k, x] : *params) v[k] = x;
  EXPECT_TRUE(s.set_params(v).empty());
  EXPECT_EQ(s.run().state, pipeline::RunState::kDone);
  std::vector<CarmenRun> runs{measure_carmen(s, log_file)};
  if (!then || !runs[0].ok) return runs;
  s.set_input(kPoseGraphEditsInput, then(runs[0]));
  EXPECT_EQ(s.rerun().state, pipeline::RunState::kDone);
  runs.push_back(measure_carmen(s, log_file));
  return runs;
}

inline CarmenRun run_carmen(const std::string& name, const std::string& preset,
                            const pipeline::ParamValues& overrides = {}) {
  return run_carmen_session(name, preset, overrides, {}).front();
}

}  // namespace agrimap::afpcp::testing
