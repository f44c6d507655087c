// Bad sweeps through the whole pipeline: an empty sweep, one without stalks (a headland),
// NaN points and a cloud without ring/time fields give a warning, never a failure, and the
// odometry keeps the motion prior (constant velocity here) instead of jumping.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

#include "model/cloud.h"
#include "model/occupancy_grid.h"
#include "pipeline/session.h"
#include "pipelines.h"
#include "test_field.h"

namespace agrimap::maize {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;

// The synthetic field seen from x = 0.05 k m (sensor frame, 10 deg down), or a bare cloud.
PointCloudFrame sweep(int k, bool with_field, bool nan, bool ring_time) {
  const auto f = testing::make_field({});
  const Eigen::Matrix3f R = Eigen::AngleAxisf(-0.174533f, Eigen::Vector3f::UnitY()).matrix();
  auto cloud = std::make_shared<Cloud>();
  if (with_field) {
    for (const auto& p : f.cloud) {
      const Eigen::Vector3f q(p.x - 0.05f * static_cast<float>(k), p.y, p.z);
      cloud->push_back(at_position(p, R * q));
    }
  }
  if (nan) {
    PointXYZIRT p{};
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    cloud->push_back(p);
  }
  PointCloudFrame fr;
  fr.stamp = 0.1 * k;
  fr.frame_id = "rslidar";
  fr.cloud = cloud;
  fr.fields = ring_time ? std::vector<std::string>{"x", "y", "z", "ring", "time"}
                        : std::vector<std::string>{"x", "y", "z"};
  return fr;
}

bool warned(const pipeline::Context& ctx, const std::string& text) {
  for (const auto& w : ctx.warnings()) {
    if (w.message.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(BadInput, WarnsAndKeepsThePrior) {
  std::vector<MemoryFrameSource::Frame> frames;
  const std::vector<PointCloudFrame> sweeps{sweep(0, true, false, true),
                                            sweep(1, true, true, true),     // NaN point
                                            sweep(2, true, false, false),   // no ring/time
                                            sweep(3, false, false, true),   // empty
                                            sweep(4, false, false, true)};  // empty again
  for (const auto& s : sweeps) frames.push_back({s.stamp, {{"cloud", Product::make(s, 0)}}});
  pipeline::Session session(make_maize_loam_pipeline(),
                            std::make_shared<MemoryFrameSource>(frames));
  const auto out = session.run();
  ASSERT_EQ(out.state, pipeline::RunState::kDone) << out.error;
  const auto& ctx = session.context();
  EXPECT_TRUE(warned(ctx, "1 non-finite points dropped"));
  EXPECT_TRUE(warned(ctx, "no ring/time fields"));
  EXPECT_TRUE(warned(ctx, "empty sweep: odometry keeps the motion prior"));
  // The two empty sweeps are one stretch, warned about once at the end of the run.
  EXPECT_TRUE(warned(ctx,
                     "sweeps 3-4 (0.3-0.4 s): 2 of 2 kept the motion prior (constant velocity): 2 "
                     "with too few stalks matched; the trajectory there is dead reckoning"));
  EXPECT_EQ(ctx.metrics().at("map.prior_sweeps"), 2.0);
  const auto* t = session.products().at("trajectory").get<Trajectory>();
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->size(), 5u);
  // 5 cm per sweep from the stalks, then constant velocity through the empty sweeps.
  for (std::size_t k = 1; k < 5; ++k) {
    const Eigen::Vector3d step = t->poses[k].position() - t->poses[k - 1].position();
    EXPECT_NEAR(step.x(), 0.05, 0.01) << k;
    EXPECT_NEAR(step.y(), 0.0, 0.01) << k;
    EXPECT_NEAR(step.z(), 0.0, 0.01) << k;
  }
}

// Mapping every 100 sweeps merges the stalks of sweep 0 only, so no stalk reaches min_hits
// (2): the Log says why the stalk products are empty, and the stalk grid still covers the path
// (it was an empty grid that no writer could export).
TEST(BadInput, NoConfirmedStalkIsSaidAndTheStalkGridStillCoversThePath) {
  std::vector<MemoryFrameSource::Frame> frames;
  for (int k = 0; k < 5; ++k) {
    const auto s = sweep(k, true, false, true);
    frames.push_back({s.stamp, {{"cloud", Product::make(s, 0)}}});
  }
  pipeline::Session session(make_maize_loam_pipeline(),
                            std::make_shared<MemoryFrameSource>(frames));
  ASSERT_TRUE(session.set_params({{"map_every", std::int64_t{100}}}).empty());
  const auto out = session.run();
  ASSERT_EQ(out.state, pipeline::RunState::kDone) << out.error;
  EXPECT_TRUE(warned(session.context(),
                     "no map stalk was merged from min_hits (2) sweeps: the stalks of 1 of 5 "
                     "sweeps were merged (every map_every-th); the stalk map, stalk grid and "
                     "plant map hold no stalk"));
  const auto* grid = session.products().at("stalk_grid").get<OccupancyGrid>();
  ASSERT_NE(grid, nullptr);
  // The path (0.2 m along x) and 1 m around it, at 0.05 m cells, and no stalk cell.
  EXPECT_NEAR(grid->geometry.width * grid->geometry.resolution, 2.2, 0.1);
  EXPECT_NEAR(grid->geometry.height * grid->geometry.resolution, 2.0, 0.1);
  for (auto v : grid->data) ASSERT_EQ(v, 0);
}

}  // namespace
}  // namespace agrimap::maize
