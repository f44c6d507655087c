// The ground cut of both pipelines says in the Log how many points it removed of how many,
// and the numbers are those of the points below the cut height (counted here directly).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/session.h"
#include "pipelines.h"
#include "test_scene.h"

namespace agrimap::lidar_odometry {
namespace {

struct Counted {
  std::size_t in_range = 0, below = 0;
};

// The test room's first sweep, seen from a LiDAR 1.2 m over base_link with no tilt: points in
// the 0.4-100 m band, and those lower than `height` over base_link.
Counted count(double height) {
  Counted c;
  const auto f = testing::sweep(testing::pose_at(0.0), 0.0);
  for (const auto& p : *f.cloud) {
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
    if (r < 0.4 || r > 100.0) continue;
    ++c.in_range;
    c.below += p.z + 1.2 < height;
  }
  return c;
}

struct CutRun {
  std::unique_ptr<pipeline::Session> session;
  std::shared_ptr<std::vector<std::string>> log = std::make_shared<std::vector<std::string>>();
};

CutRun run(const std::shared_ptr<const pipeline::PipelineDef>& def, double height) {
  CutRun r;
  r.session = std::make_unique<pipeline::Session>(def, testing::room_source(2));
  r.session->context().set_log_callback(
      [log = r.log](const pipeline::LogEntry& e) { log->push_back(e.source + ": " + e.message); });
  EXPECT_TRUE(r.session
                  ->set_params({{"sensor_height", 1.2},
                                {"sensor_tilt", 0.0},
                                {"remove_ground", true},
                                {"ground_height", height}})
                  .empty());
  const auto out = r.session->run();
  EXPECT_EQ(out.state, pipeline::RunState::kDone) << out.error;
  return r;
}

::testing::AssertionResult logged(const CutRun& r, const std::string& text) {
  std::string all;
  for (const auto& l : *r.log) {
    if (l.find(text) != std::string::npos) return ::testing::AssertionSuccess();
    all += "\n  " + l;
  }
  return ::testing::AssertionFailure() << "'" << text << "' not in the log:" << all;
}

TEST(GroundCut, BothPipelinesLogHowManyPointsOfHowManyTheCutRemoved) {
  // 0.15 m: the floor (1.2 m under the LiDAR, pitched by at most 0.02 rad) goes, walls stay.
  const Counted c = count(0.15);
  ASSERT_GT(c.below, 1000u);
  ASSERT_LT(c.below, c.in_range / 2);
  const std::string line = "ground cut: removed " + std::to_string(c.below) + " of " +
                           std::to_string(c.in_range) + " points (lower than 0.15 m";
  const CutRun gicp = run(make_gicp_pipeline(), 0.15);
  EXPECT_TRUE(logged(gicp, "downsample: " + line));
  EXPECT_EQ(gicp.session->context().metrics().at("downsample.ground_removed"),
            static_cast<double>(c.below));
  const CutRun loam = run(make_loam_pipeline(), 0.15);
  EXPECT_TRUE(logged(loam, "features: " + line));
  EXPECT_EQ(loam.session->context().metrics().at("features.ground_removed"),
            static_cast<double>(c.below));
}

TEST(GroundCut, ACutUnderTheFloorRemovesNothingAndSaysSo) {
  const Counted c = count(-1.0);
  ASSERT_EQ(c.below, 0u);
  EXPECT_TRUE(logged(run(make_gicp_pipeline(), -1.0),
                     "downsample: ground cut: removed 0 of " + std::to_string(c.in_range)));
}

}  // namespace
}  // namespace agrimap::lidar_odometry
