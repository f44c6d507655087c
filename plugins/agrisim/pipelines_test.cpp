// Every agrisim pipeline: its declarations are valid, the defaults that moved into the
// simulators' structs are the ones `plugins --json` printed before, and changing any
// parameter re-runs exactly its "simulate" step (on a small scene, so that it is fast).
#include <gtest/gtest.h>

#include "greenhouse_pipeline.h"
#include "maize_pipeline.h"
#include "orchard_pipeline.h"
#include "pipeline/session.h"
#include "pipeline/testing/param_rerun_check.h"
#include "uav_pipeline.h"

namespace agrimap::agrisim {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::ParamValues;

// The pipelines take no input: one empty frame drives their batch step.
std::shared_ptr<pipeline::FrameSource> one_empty_frame() {
  return std::make_shared<MemoryFrameSource>(std::vector<MemoryFrameSource::Frame>{{0.0, {}}});
}

struct Case {
  const char* name;
  std::shared_ptr<const pipeline::PipelineDef> (*make)();
  ParamValues small;  // a scene small enough to simulate once per parameter
};

class AgrisimPipelines : public ::testing::TestWithParam<Case> {};

TEST_P(AgrisimPipelines, EveryParameterRerunsExactlyTheSimulation) {
  const auto def = GetParam().make();
  EXPECT_TRUE(def->declaration_errors.empty()) << def->declaration_errors.front();
  ASSERT_EQ(def->steps.size(), 1u);
  for (const auto& p : def->params) {
    EXPECT_EQ(p.affects, std::vector<std::string>{"simulate"}) << p.key;
  }
  const auto mismatches =
      pipeline::testing::param_rerun_mismatches(def, one_empty_frame, GetParam().small);
  for (const auto& m : mismatches) ADD_FAILURE() << m;
}

using I = std::int64_t;
INSTANTIATE_TEST_SUITE_P(
    All, AgrisimPipelines,
    ::testing::Values(Case{"greenhouse",
                           make_greenhouse_pipeline,
                           {{"rows", I{1}},
                            {"row_length", 0.6},
                            {"lad", 0.5},
                            {"lidar_rings", I{2}},
                            {"azimuth_steps", I{90}},
                            {"duration", 0.25}}},
                      Case{"orchard",
                           make_orchard_pipeline,
                           {{"row_length", 2.0}, {"speed", 2.0}, {"laser_rate", 2.0}}},
                      Case{"maize",
                           make_maize_pipeline,
                           {{"rows", I{3}},
                            {"row_length", 1.0},
                            {"headland", 0.5},
                            {"plant_spacing", 0.5},
                            {"passes", I{1}},
                            {"azimuth_steps", I{90}},
                            {"duration", 0.25}}},
                      Case{"uav",
                           make_uav_pipeline,
                           {{"area_ha", 0.01},
                            {"row_length", 10.0},
                            {"density", 20.0},
                            {"raster_resolution", 0.5}}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Defaults that were table entries and now are member initialisers.
TEST(AgrisimDefaults, AreThoseTheTablesDeclared) {
  const auto gh = make_greenhouse_pipeline()->defaults();
  EXPECT_EQ(std::get<double>(gh.at("leaf_area_cm2")), 21.2);  // stored as 21.2e-4 m^2
  EXPECT_EQ(std::get<std::int64_t>(gh.at("seed")), 1);
  EXPECT_EQ(std::get<std::string>(gh.at("compression")), "lz4");
  const auto orchard = make_orchard_pipeline()->defaults();
  EXPECT_EQ(std::get<double>(orchard.at("odom_left_error")), 0.01);
  EXPECT_EQ(std::get<double>(orchard.at("odom_right_error")), -0.005);
  EXPECT_EQ(std::get<double>(orchard.at("odom_slip")), 0.05);
  EXPECT_EQ(std::get<bool>(orchard.at("odometry")), true);
  const auto maize = make_maize_pipeline()->defaults();
  EXPECT_EQ(std::get<double>(maize.at("tilt")), -10.0);
  EXPECT_EQ(std::get<std::string>(maize.at("growth_days")), "48");
  EXPECT_EQ(std::get<double>(maize.at("odom_left_error")), 0.004);
  EXPECT_EQ(std::get<std::int64_t>(make_uav_pipeline()->defaults().at("epsg")), 25833);
}

}  // namespace
}  // namespace agrimap::agrisim
