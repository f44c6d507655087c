// End to end: a short agrisim maize run (48 days, ~10 m at 0.5 m/s), written as a bag and read
// back through io, then maize_loam against the 3D ground truth: the paper's relative end-point
// error (Table 4) and the APE. bench/table4.sh runs the longer rows through the CLI.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "eval/trajectory.h"
#include "io/dataset.h"
#include "maize_pipeline.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"
#include "pipelines.h"

namespace agrimap::maize {
namespace {

namespace fs = std::filesystem;
using pipeline::RunState;
using pipeline::Session;

fs::path simulate_run(const pipeline::ParamValues& v, const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() /
      (name + "_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(d);
  Session s(agrisim::make_maize_pipeline(),
            std::make_shared<pipeline::MemoryFrameSource>(
                std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  EXPECT_TRUE(s.set_params(v).empty());
  EXPECT_EQ(s.run().state, RunState::kDone);
  const auto* rec = s.products().at("recording").get<pipeline::ExportablePtr>();
  EXPECT_TRUE((*rec)->write(d.string(), s.context()).ok());
  return d;
}

fs::path simulate() {
  static const fs::path dir =
      simulate_run({{"duration", 20.0}, {"growth_days", std::string("48")}}, "maize_e2e");
  return dir;
}

struct Score {
  double length = 0, end = 0;  // [m] true path, end-point error
  double ape_mean = 0;         // [m]
  double yaw_end = 0;          // [deg] heading error at the last pose
  std::map<std::string, double> metrics;
};

// maize_loam on the recording in `dir` with `params`, scored against its ground truth.
Score score(const fs::path& dir, const pipeline::ParamValues& params = {}) {
  Score r;
  auto truth = read_tum((dir / "ground_truth.tum").string());
  EXPECT_TRUE(truth.ok()) << truth.error();
  const auto def = make_maize_loam_pipeline();
  auto ds = io::open_dataset((dir / "maize.bag").string());
  EXPECT_TRUE(ds.ok()) << ds.error();
  auto src = io::make_frame_source(*ds, *def);
  EXPECT_TRUE(src.ok()) << src.error();
  if (!truth.ok() || !ds.ok() || !src.ok()) return r;
  Session s(def, *src);
  EXPECT_TRUE(s.set_params(params).empty());
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = s.run();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(out.state, RunState::kDone) << out.error;
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  EXPECT_NE(est, nullptr);
  if (!est || est->size() < 50u) return r;
  eval::ApeOptions ao;
  ao.alignment = eval::Alignment::kOrigin;
  ao.association.max_diff = 0.06;
  auto ape = eval::compute_ape(*truth, *est, ao);
  EXPECT_TRUE(ape.ok()) << ape.error();
  // Table 4: distance of the end point from the goal over the path length, both paths from
  // their start pose: the estimate lives in the robot's start frame, which stands pitched and
  // rolled on the sloped ground, so its travel is turned by the start poses' rotations
  // (bench/endpoint.py's "end aligned"; translation only, the 1.2 deg start pitch alone made
  // a perfect estimate 2 % off over 10 m).
  auto al = eval::associate_trajectories(*truth, *est, ao.association);
  EXPECT_TRUE(al.ok()) << al.error();
  if (!ape.ok() || !al.ok()) return r;
  const auto travel = [](const Trajectory& t) {
    return Eigen::Vector3d(t.poses.back().position() - t.poses.front().position());
  };
  const Eigen::Matrix3d R0 = al->ref.poses.front().T_world_body.rotation() *
                             al->est.poses.front().T_world_body.rotation().transpose();
  r.end = (travel(al->ref) - R0 * travel(al->est)).norm();
  r.length = al->ref.path_length();
  r.ape_mean = ape->translation.mean;
  const auto yaw = [](const Trajectory& t) {
    const Eigen::Matrix3d R = t.poses.front().T_world_body.rotation().transpose() *
                              t.poses.back().T_world_body.rotation();
    return std::atan2(R(1, 0), R(0, 0));
  };
  r.yaw_end = std::remainder(yaw(al->est) - yaw(al->ref), 2 * M_PI) * 180.0 / M_PI;
  r.metrics = s.context().metrics();
  std::cout << "frames " << est->size() << ", path " << r.length << " m, end-point error " << r.end
            << " m (" << 100.0 * r.end / r.length << " %), APE mean/max " << ape->translation.mean
            << " / " << ape->translation.max << " m, heading error " << r.yaw_end << " deg, "
            << static_cast<double>(est->size()) / secs << " frames/s\n";
  for (const auto& [k, v] : r.metrics) std::cout << k << " = " << v << "\n";
  return r;
}

TEST(MaizeEndToEnd, RelativeEndPointErrorAndApe) {
  const Score r = score(simulate());
  EXPECT_GT(r.length, 8.0);
  // The paper: 0.88 % at 48 days over 34 m. Measured here (2026-12-25): 0.31 % and an APE of
  // 0.03 m over 10 m; the bounds leave room for other seeds, not for losing the ground or the
  // stalks (wheel odometry alone: 4.2 %, 0.12 m, measured translation only).
  EXPECT_LT(r.end / r.length, 0.015);
  EXPECT_LT(r.ape_mean, 0.12);
  EXPECT_GT(r.metrics.at("map.stalks_matched_per_sweep"), 15.0);
  EXPECT_GT(r.metrics.at("map.association_success"), 0.9);
}

// Over a row end and the 0.3 m headland turn into the next lane (48 days, 6 m rows: 8 m out,
// the turn, 4 m back): the heading error taken through the turn. Measured (2026-12-25): 2.1 deg;
// with the paper's ROI ahead, the planting lines along x and the turn's sweeps registered
// (roi_behind=0 max_row_angle=0 max_turn=0) 8.1 deg, wheel odometry alone 5.9 deg. The
// end-point error (4.0 %) is mostly height, from the pitch taken at the row end (see
// docs/benchmarks/maize.md); the bound only guards against losing the lanes.
TEST(MaizeEndToEnd, HoldsThroughTheHeadlandTurn) {
  const fs::path dir =
      simulate_run({{"duration", 26.0}, {"growth_days", std::string("48")}, {"row_length", 6.0}},
                   "maize_e2e_turn");
  const Score r = score(dir);
  EXPECT_GT(r.length, 12.0);
  EXPECT_LT(std::abs(r.yaw_end), 4.0);
  EXPECT_LT(r.end / r.length, 0.05);
  EXPECT_GT(r.metrics.at("map.stalks_matched_per_sweep"), 15.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::maize
