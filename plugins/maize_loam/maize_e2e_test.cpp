// End to end: a short agrisim maize run (48 days, ~10 m at 0.5 m/s), written as a bag and read
// back through io, then maize_loam against the 3D ground truth: the paper's relative end-point
// error (Table 4) and the APE. bench/table4.sh runs the longer rows through the CLI.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>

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

fs::path simulate() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() /
        ("maize_e2e_" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(d);
    Session s(agrisim::make_maize_pipeline(),
              std::make_shared<pipeline::MemoryFrameSource>(
                  std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
    const pipeline::ParamValues v{{"duration", 20.0}, {"growth_days", std::string("48")}};
    EXPECT_TRUE(s.set_params(v).empty());
    EXPECT_EQ(s.run().state, RunState::kDone);
    const auto* rec = s.products().at("recording").get<pipeline::ExportablePtr>();
    EXPECT_TRUE((*rec)->write(d.string(), s.context()).ok());
    return d;
  }();
  return dir;
}

TEST(MaizeEndToEnd, RelativeEndPointErrorAndApe) {
  auto truth = read_tum((simulate() / "ground_truth.tum").string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  const auto def = make_maize_loam_pipeline();
  auto ds = io::open_dataset((simulate() / "maize.bag").string());
  ASSERT_TRUE(ds.ok()) << ds.error();
  auto src = io::make_frame_source(*ds, *def);
  ASSERT_TRUE(src.ok()) << src.error();
  Session s(def, *src);
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = s.run();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(est, nullptr);
  ASSERT_GT(est->size(), 50u);
  eval::ApeOptions ao;
  ao.alignment = eval::Alignment::kOrigin;
  ao.association.max_diff = 0.06;
  auto ape = eval::compute_ape(*truth, *est, ao);
  ASSERT_TRUE(ape.ok()) << ape.error();
  // Table 4: distance of the end point from the goal over the path length, both paths from
  // their start (translation only: the estimate starts level, the truth pitched by the slope,
  // and rotating one onto the other would tilt the whole path).
  auto al = eval::associate_trajectories(*truth, *est, ao.association);
  ASSERT_TRUE(al.ok()) << al.error();
  const auto travel = [](const Trajectory& t) {
    return Eigen::Vector3d(t.poses.back().position() - t.poses.front().position());
  };
  const double end_err = (travel(al->ref) - travel(al->est)).norm();
  const double length = al->ref.path_length();
  std::cout << "frames " << est->size() << ", path " << length << " m, end-point error " << end_err
            << " m (" << 100.0 * end_err / length << " %), APE mean/max " << ape->translation.mean
            << " / " << ape->translation.max << " m, " << static_cast<double>(est->size()) / secs
            << " frames/s\n";
  for (const auto& [k, v] : s.context().metrics()) std::cout << k << " = " << v << "\n";
  EXPECT_GT(length, 8.0);
  // The paper: 0.88 % at 48 days over 34 m. Measured here: 0.53 % and an APE of 0.07 m over
  // 10 m; the bounds leave room for other seeds, not for losing the ground or the stalks
  // (wheel odometry alone: 4.2 %, 0.12 m).
  EXPECT_LT(end_err / length, 0.015);
  EXPECT_LT(ape->translation.mean, 0.12);
  EXPECT_GT(s.context().metrics().at("map.stalks_matched_per_sweep"), 15.0);
  EXPECT_GT(s.context().metrics().at("map.association_success"), 0.9);
}

}  // namespace
}  // namespace agrimap::maize
