// The `hector` pipeline: its definition and preset, a loop through the synthetic room without
// odometry against the true poses (APE), and bad scans in a stream.
#include "pipelines.h"

#include <gtest/gtest.h>

#include <ctime>
#include <iostream>
#include <limits>

#include "eval/trajectory.h"
#include "pipeline/preset.h"
#include "pipeline/session.h"
#include "pipeline/testing/stream_source.h"
#include "test_scenes.h"

namespace agrimap::hector {
namespace {

using pipeline::RunState;
using pipeline::Session;

using pipeline::testing::stream_source;
using pipeline::testing::warned;

TEST(HectorPipeline, DefinitionReadsWellAndUsesHectorsDefaults) {
  const auto def = make_hector_pipeline();
  EXPECT_EQ(def->id, "hector");
  EXPECT_EQ(def->label, "Hector SLAM (baseline)");
  EXPECT_EQ(def->declaration_errors, std::vector<std::string>{});
  ASSERT_EQ(def->inputs.size(), 1u);
  EXPECT_EQ(def->inputs[0].name, "scan");
  ASSERT_EQ(def->steps.size(), 3u);
  EXPECT_EQ(def->steps[0].id, "hector");
  EXPECT_TRUE(def->steps[0].stateful);
  EXPECT_EQ(def->steps[0].outputs,
            (std::vector<std::string>{"hector_state", "pose", "scan_map", "local_map"}));
  EXPECT_EQ(def->exports, (std::vector<std::string>{"trajectory", "map"}));
  const auto v = def->defaults();
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("laser_min_dist")), 0.4);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("laser_max_dist")), 30.0);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("map_resolution")), 0.05);
  EXPECT_EQ(std::get<std::int64_t>(v.at("map_multi_res_levels")), 3);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("update_factor_free")), 0.4);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("update_factor_occupied")), 0.9);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("map_update_distance_thresh")), 0.4);
  EXPECT_DOUBLE_EQ(std::get<double>(v.at("map_update_angle_thresh")), 0.9);
  for (const auto& p : def->params) {
    EXPECT_FALSE(p.help.empty()) << p.key;
    EXPECT_EQ(p.affects, std::vector<std::string>{"hector"}) << p.key;
  }
}

TEST(HectorPipeline, ShippedPresetSetsTheTim310RangeBand) {
  const auto def = make_hector_pipeline();
  auto preset = pipeline::load_preset(
      std::string(AGRIMAP_BINARY_DIR) + "/lib/agrimap/plugins/presets/tim310-rows.json",
      [&](const std::string& id) { return id == def->id ? def : nullptr; });
  ASSERT_TRUE(preset.ok()) << preset.error();
  EXPECT_EQ(preset->name, "tim310-rows");
  EXPECT_DOUBLE_EQ(std::get<double>(preset->values.at("laser_min_dist")), 0.05);
  EXPECT_DOUBLE_EQ(std::get<double>(preset->values.at("laser_max_dist")), 4.0);
}

TEST(HectorPipeline, RoomLoopWithoutOdometryStaysCloseToTheTruth) {
  const auto walls = testing::room_with_box();
  const auto poses = testing::loop_poses(60);
  std::vector<LaserScan> scans;
  Trajectory truth;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const double t = 0.1 * static_cast<double>(k);
    scans.push_back(testing::scan_of(walls, poses[k], t, 720));
    truth.poses.push_back(Pose3{t, to_isometry(poses[k])});
  }
  Session s(make_hector_pipeline(), stream_source(scans));
  const std::clock_t c0 = std::clock();  // CPU time: the run is single-threaded
  const auto out = s.run();
  const double seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(est, nullptr);
  ASSERT_EQ(est->size(), 60u);
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kOrigin;  // Hector starts at the identity
  auto ape = eval::compute_ape(truth, *est, o);
  ASSERT_TRUE(ape.ok()) << ape.error();
  std::cout << "room loop: APE mean " << ape->translation.mean << " m, max " << ape->translation.max
            << " m; " << 60.0 / seconds << " scans/s (CPU time)\n";
  EXPECT_EQ(ape->associated, 60u);
  EXPECT_LT(ape->translation.max, 0.05);
  EXPECT_LT(ape->rotation.max, 1.0);  // [deg]
  // Most of that is one offset of every pose but the first: the map puts a surface at the
  // centre of the cell its first hits fell in, up to half a cell (3.5 cm at 0.05 m) off.
  o.alignment = eval::Alignment::kSE2;
  auto aligned = eval::compute_ape(truth, *est, o);
  ASSERT_TRUE(aligned.ok()) << aligned.error();
  std::cout << "room loop: APE after SE(2) alignment mean " << aligned->translation.mean
            << " m, max " << aligned->translation.max << " m\n";
  EXPECT_LT(aligned->translation.mean, 0.01);
  const auto* map = s.products().at("map").get<OccupancyGrid>();
  ASSERT_NE(map, nullptr);
  EXPECT_TRUE(map->valid());
  EXPECT_DOUBLE_EQ(map->resolution(), 0.05);
  EXPECT_FALSE(warned(s, "weak"));
}

TEST(HectorPipeline, BadScansInTheStreamAreSkippedWithAWarning) {
  const auto walls = testing::room_with_box();
  std::vector<LaserScan> scans;
  for (int k = 0; k < 8; ++k) scans.push_back(testing::scan_of(walls, {0.02 * k, 0, 0}, 0.1 * k));
  scans[2].ranges.clear();                                                      // empty
  for (auto& r : scans[3].ranges) r = std::numeric_limits<float>::quiet_NaN();  // all NaN
  for (auto& r : scans[4].ranges) r = 0.0f;                                     // zero ranges
  scans[5] = testing::scan_of(walls, {0.1, 0, 0}, 0.5, 271);                    // other beams
  Session s(make_hector_pipeline(), stream_source(scans));
  const auto out = s.run();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  EXPECT_TRUE(warned(s, "no usable return"));
  EXPECT_TRUE(warned(s, "3 of 8 scans had no usable return"));
  const auto* est = s.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(est, nullptr);
  ASSERT_EQ(est->size(), 8u);
  EXPECT_NEAR(est->poses[7].position().x(), 0.14, 0.02);
}

}  // namespace
}  // namespace agrimap::hector
