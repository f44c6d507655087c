// Every parameter of both pipelines re-runs exactly the steps that read it and those
// downstream, on three sweeps of the test room.
#include <gtest/gtest.h>

#include <vector>

#include "pipeline/testing/param_rerun_check.h"
#include "pipelines.h"
#include "test_scene.h"

namespace agrimap::lidar_odometry {
namespace {

std::shared_ptr<pipeline::FrameSource> three_sweeps() { return testing::room_source(3); }

class ParamRerun
    : public ::testing::TestWithParam<std::shared_ptr<const pipeline::PipelineDef> (*)()> {};

TEST_P(ParamRerun, EachParameterReRunsExactlyTheStepsReadingItAndThoseDownstream) {
  const auto def = GetParam()();
  EXPECT_EQ(def->declaration_errors, std::vector<std::string>{});
  EXPECT_EQ(pipeline::testing::param_rerun_mismatches(def, three_sweeps),
            std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(BothPipelines, ParamRerun,
                         ::testing::Values(make_gicp_pipeline, make_loam_pipeline),
                         [](const auto& info) { return info.param()->id; });

TEST(DerivedAffects, SharedParametersAffectTheStepsOfTheirPipeline) {
  using Ids = std::vector<std::string>;
  EXPECT_EQ(make_gicp_pipeline()->find_param("range_min")->affects, (Ids{"downsample"}));
  EXPECT_EQ(make_loam_pipeline()->find_param("range_min")->affects, (Ids{"features"}));
  // The ground cut of both pipelines' first step reads the mounting.
  EXPECT_EQ(make_gicp_pipeline()->find_param("sensor_tilt")->affects,
            (Ids{"downsample", "trajectory", "map"}));
  EXPECT_EQ(make_loam_pipeline()->find_param("sensor_tilt")->affects,
            (Ids{"features", "trajectory", "map"}));
  EXPECT_EQ(make_loam_pipeline()->find_param("huber_scale")->affects,
            (Ids{"scan_to_scan", "mapping"}));
  EXPECT_EQ(make_gicp_pipeline()->find_param("huber_scale"), nullptr);
  EXPECT_EQ(make_loam_pipeline()->find_param("solver"), nullptr);
}

}  // namespace
}  // namespace agrimap::lidar_odometry
