// End to end on agrisim's orchard rows (the paper's Sec. 4.1 runs): the recording written as a
// ROS 1 bag and read back through io, then `phasecorr` against the true trajectory: the
// distance driven and the final heading (Table 1's figures), default, paper and refined settings.
#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "geometry2d.h"
#include "io/dataset.h"
#include "orchard_sim.h"
#include "pipeline/exportable.h"
#include "pipeline/preset.h"
#include "pipeline/session.h"
#include "pipelines.h"

namespace agrimap::phasecorr {
namespace {

namespace fs = std::filesystem;
using pipeline::RunState;
using pipeline::Session;

struct Scene {
  fs::path bag;
  Trajectory truth;
};

Scene simulate(const std::string& variant, double height, double length) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("phasecorr_" + variant + "_" + std::to_string(height) + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  agrisim::OrchardRunConfig c;
  c.scene.variant = variant;
  c.scene.row_length = length;
  c.mount_height = height;
  c.record_odometry = false;
  pipeline::Context ctx;
  auto run = agrisim::simulate_orchard(c, ctx);
  EXPECT_TRUE(run.ok());
  Scene s{dir / run->recording.bag_name, run->recording.truth};
  auto ex = agrisim::make_exportable(std::move(run->recording), io::BagCompression::kNone);
  EXPECT_TRUE(ex->write(dir.string(), ctx).ok());
  return s;
}

struct Figures {
  double distance = 0, true_distance = 0, heading_error = 0;  // [m], [m], [deg]
  std::size_t frames = 0;
};

Figures run(const Scene& scene, const pipeline::ParamValues& values) {
  const auto def = make_phasecorr_pipeline();
  auto ds = io::open_dataset(scene.bag.string());
  EXPECT_TRUE(ds.ok());
  auto src = io::make_frame_source(*ds, *def);
  EXPECT_TRUE(src.ok());
  Session s(def, *src);
  EXPECT_TRUE(s.set_params(values).empty());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(s.run().state, RunState::kDone);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& t = *s.products().at("trajectory").get<Trajectory>();
  Figures f;
  f.frames = t.size();
  auto planar = [](const Trajectory& tr, std::size_t k) {
    return to_pose2(tr.poses[k].T_world_body);
  };
  const Pose2 a = planar(t, 0), b = planar(t, t.size() - 1);
  const Pose2 ta = planar(scene.truth, 0), tb = planar(scene.truth, scene.truth.size() - 1);
  f.distance = afpcp::distance(a, b);
  f.true_distance = afpcp::distance(ta, tb);
  f.heading_error = std::abs(angle_difference(b.yaw - a.yaw, tb.yaw - ta.yaw)) * 180.0 / M_PI;
  std::cout << "frames " << f.frames << ", distance " << f.distance << " m of " << f.true_distance
            << " m, heading error " << f.heading_error << " deg, " << f.frames / secs
            << " scans/s\n";
  return f;
}

// Regression bounds with a margin, not the paper's averages (0.45 m, 10.62 deg): with the
// defaults (the paper's registration) this row measures 15.78 m of 18 m and ends 25.9 deg off
// (15.15 m and 3.3 deg while the reference's rotation image was windowed twice, a bug); other
// rows lose the heading too (docs/benchmarks/phasecorr.md), so the bounds are loose.
TEST(Orchard, AppleTrunkRowIsMeasuredWithinTodaysBounds) {
  const Scene scene = simulate("apple", 0.4, 16.0);
  const Figures f = run(scene, {});
  ASSERT_GT(f.frames, 400u);
  EXPECT_NEAR(f.distance, f.true_distance, 0.2 * f.true_distance);
  EXPECT_LT(f.heading_error, 40.0);
}

// Our additions on the vineyard canopy row, one of the two they were chosen on (on most other
// rows they do worse than the defaults). With keyframes the search is centred on the last
// pose, so where the run ends is chaotic: a rounding-level change of the DFT flips a near-tie
// peak and the run takes another path. Three DFTs gave 17.62 m of 18 m / 9.5 deg (cv::dft),
// 15.06 m / 30.7 deg (FFTW planned by FFTW_MEASURE) and 16.65 m / 46.7 deg (FFTW_ESTIMATE, the
// one used), hence the loose bounds.
TEST(Orchard, AdditionsOnTheVineyardCanopyRow) {
  const Scene scene = simulate("vineyard", 1.2, 16.0);
  const Figures f = run(scene, {{"image_size", std::int64_t{512}},
                                {"cell_size", 0.02},
                                {"crop", std::int64_t{50}},
                                {"rotation_method", std::string("sides")},
                                {"passes", std::int64_t{2}},
                                {"hanning", false},
                                {"derotate", true},
                                {"keyframe_distance", 0.3},
                                {"keyframe_angle", 10.0}});
  ASSERT_GT(f.frames, 400u);
  EXPECT_NEAR(f.distance, f.true_distance, 0.2 * f.true_distance);
  EXPECT_LT(f.heading_error, 60.0);
}

// The shipped `refined` preset (chosen on this row and the apple trunk row) on the vineyard
// canopy row: 17.68 m of 18 m and 0.3 deg in the bench (docs/benchmarks/phasecorr.md).
TEST(Orchard, RefinedPresetOnTheVineyardCanopyRow) {
  const auto def = make_phasecorr_pipeline();
  auto preset = pipeline::load_preset(
      std::string(AGRIMAP_BINARY_DIR) + "/lib/agrimap/plugins/presets/refined.json",
      [&](const std::string& id) { return id == def->id ? def : nullptr; });
  ASSERT_TRUE(preset.ok()) << preset.error();
  const Scene scene = simulate("vineyard", 1.2, 16.0);
  const Figures f = run(scene, preset->values);
  ASSERT_GT(f.frames, 400u);
  EXPECT_NEAR(f.distance, f.true_distance, 0.05 * f.true_distance);
  EXPECT_LT(f.heading_error, 3.0);
}

}  // namespace
}  // namespace agrimap::phasecorr
