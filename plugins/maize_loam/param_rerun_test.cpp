// Every parameter of maize_loam re-runs exactly the steps that read it (their config slice
// holds one of its members) and those downstream, on three sweeps of a synthetic field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "model/cloud.h"
#include "pipeline/testing/param_rerun_check.h"
#include "pipelines.h"
#include "test_field.h"

namespace agrimap::maize {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;

// The synthetic field seen from x = 0.05 k m, in the sensor frame tilted 10 deg down.
PointCloudFrame sweep(int k) {
  const auto f = testing::make_field({});
  const Eigen::Matrix3f R_sensor_level =
      Eigen::AngleAxisf(-0.174533f, Eigen::Vector3f::UnitY()).matrix();
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : f.cloud) {
    Eigen::Vector3f q(p.x - 0.05f * static_cast<float>(k), p.y, p.z);
    q = R_sensor_level * q;
    cloud->push_back(at_position(p, q));
  }
  PointCloudFrame fr;
  fr.stamp = 0.1 * k;
  fr.frame_id = "rslidar";
  fr.cloud = cloud;
  fr.fields = {"x", "y", "z", "intensity", "ring", "time"};
  return fr;
}

std::shared_ptr<pipeline::FrameSource> source() {
  std::vector<MemoryFrameSource::Frame> frames;
  for (int k = 0; k < 3; ++k) frames.push_back({0.1 * k, {{"cloud", Product::make(sweep(k), 0)}}});
  return std::make_shared<MemoryFrameSource>(frames);
}

TEST(ParamRerun, EachParameterReRunsExactlyTheStepsReadingItAndThoseDownstream) {
  const auto def = make_maize_loam_pipeline();
  EXPECT_EQ(def->declaration_errors, std::vector<std::string>{});
  // map_every 2 so that the third sweep is registered against the map.
  EXPECT_EQ(pipeline::testing::param_rerun_mismatches(def, source, {{"map_every", 2}}),
            std::vector<std::string>{});
}

TEST(DerivedAffects, SharedParametersAffectEveryStepThatReadsThem) {
  const auto def = make_maize_loam_pipeline();
  using Ids = std::vector<std::string>;
  EXPECT_EQ(def->find_param("sensor_height")->affects,
            (Ids{"ground", "odometry", "mapping", "map"}));
  EXPECT_EQ(def->find_param("association_gate")->affects, (Ids{"odometry", "mapping"}));
  EXPECT_EQ(def->find_param("dbscan_eps")->affects, (Ids{"stalks"}));
  EXPECT_EQ(def->find_param("map_every")->affects, (Ids{"mapping"}));
}

}  // namespace
}  // namespace agrimap::maize
