// Bad sweeps (empty, only NaN points, a single point, for LOAM no ring field) give a warning
// and the constant-velocity prior, never a crash or a jump, and the odometry goes on after.
#include <gtest/gtest.h>

#include <limits>

#include "pipeline/session.h"
#include "pipelines.h"
#include "test_scene.h"

namespace agrimap::lidar_odometry {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;

PointCloudFrame with_points(const std::vector<PointXYZIRT>& pts, double stamp) {
  auto c = std::make_shared<Cloud>();
  for (const auto& p : pts) c->push_back(p);
  return testing::frame_of(c, stamp);
}

// Sweeps 0-2 and 6-8 are good; 3 is empty, 4 only NaN, 5 a single point.
std::vector<MemoryFrameSource::Frame> frames_with_bad_sweeps() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<MemoryFrameSource::Frame> out;
  for (int k = 0; k < 9; ++k) {
    const double t = 0.1 * k;
    PointCloudFrame f = testing::sweep(testing::pose_at(t), t);
    if (k == 3) f = with_points({}, t);
    if (k == 4)
      f = with_points(std::vector<PointXYZIRT>(100, PointXYZIRT{{{nan, nan, nan, 1}}}), t);
    if (k == 5) f = with_points({PointXYZIRT{{{1.0f, 2.0f, 0.5f, 1.0f}}}}, t);
    out.push_back({t, {{"cloud", Product::make(std::move(f), 0)}}});
  }
  return out;
}

struct Outcome {
  Trajectory trajectory;
  std::vector<std::string> warnings;
};

Outcome run(const std::shared_ptr<const pipeline::PipelineDef>& def,
            std::vector<MemoryFrameSource::Frame> frames) {
  pipeline::Session s(def, std::make_shared<MemoryFrameSource>(std::move(frames)));
  // With the LiDAR at base_link the trajectory is the LiDAR's; the room's floor is a surface
  // to match, not ground rings that move with the sensor.
  EXPECT_TRUE(s.set_params({{"sensor_height", 0.0}, {"sensor_tilt", 0.0}, {"remove_ground", false}})
                  .empty());
  const auto out = s.run();
  EXPECT_EQ(out.state, pipeline::RunState::kDone) << out.error;
  Outcome r;
  if (const auto* t = s.products().at("trajectory").get<Trajectory>()) r.trajectory = *t;
  for (const auto& w : s.context().warnings()) r.warnings.push_back(w.message);
  return r;
}

// Poses relative to the first sweep's.
Eigen::Isometry3d truth(int k) {
  return testing::pose_at(0.0).inverse() * testing::pose_at(0.1 * k);
}

// `tolerance` of the prior's continuation: GICP repeats it exactly; LOAM's poses are the
// mapping's correction times the odometry's prior, and the correction moved by 6 mm between
// sweeps 1 and 2.
void expect_prior_then_recovery(const Outcome& r, double tolerance) {
  ASSERT_EQ(r.trajectory.size(), 9u);
  const auto& P = r.trajectory.poses;
  // Sweeps 3-5 continue the motion of sweep 2 exactly.
  const Eigen::Isometry3d motion = P[1].T_world_body.inverse() * P[2].T_world_body;
  for (int k = 3; k <= 5; ++k) {
    const Eigen::Isometry3d expected = P[static_cast<std::size_t>(k) - 1].T_world_body * motion;
    EXPECT_LT((expected.matrix() - P[static_cast<std::size_t>(k)].T_world_body.matrix()).norm(),
              tolerance)
        << "sweep " << k;
  }
  // Sweep 6 is matched again (against sweep 2) and is back on the true pose.
  for (int k : {2, 6, 8}) {
    EXPECT_LT((P[static_cast<std::size_t>(k)].position() - truth(k).translation()).norm(), 0.03)
        << "sweep " << k;
  }
}

TEST(BadInput, GicpKeepsThePriorWithAWarningPerBadSweep) {
  const Outcome r = run(make_gicp_pipeline(), frames_with_bad_sweeps());
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0],
            "sweep with 0 usable points (fewer than min_points 50): pose from the "
            "constant-velocity prior");
  EXPECT_EQ(r.warnings[2],
            "sweep with 1 usable points (fewer than min_points 50): pose from the "
            "constant-velocity prior");
  expect_prior_then_recovery(r, 1e-9);
}

TEST(BadInput, LoamKeepsThePriorWithAWarningPerBadSweep) {
  const Outcome r = run(make_loam_pipeline(), frames_with_bad_sweeps());
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0], "empty sweep: no LOAM features: pose from the constant-velocity prior");
  EXPECT_EQ(r.warnings[1],
            "sweep with 0 edge and 0 planar features: pose from the constant-velocity prior");
  expect_prior_then_recovery(r, 0.01);
}

TEST(BadInput, LoamWithoutRingsWarnsAndKeepsThePrior) {
  auto frames = frames_with_bad_sweeps();
  for (int k = 3; k <= 5; ++k) {  // good sweeps again, but without the ring field
    const double t = 0.1 * k;
    PointCloudFrame f = testing::sweep(testing::pose_at(t), t);
    f.fields = {"x", "y", "z", "intensity"};
    frames[static_cast<std::size_t>(k)] = {t, {{"cloud", Product::make(std::move(f), 0)}}};
  }
  const Outcome r = run(make_loam_pipeline(), frames);
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0],
            "the cloud has no 'ring' field: LOAM needs the scan lines for its curvature; no "
            "features: pose from the constant-velocity prior");
  expect_prior_then_recovery(r, 0.01);
}

}  // namespace
}  // namespace agrimap::lidar_odometry
