// Deskew against a sweep made with known motion: a LiDAR turning at 95 deg/s (a headland turn)
// and driving 0.5 m/s sees fixed points at its firing times; deskewed with the motion of the
// interval before, every point is where the sensor at the stamp sees it.
#include "deskew.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/cloud.h"
#include "model/odometry.h"
#include "pipeline/session.h"
#include "pipelines.h"
#include "test_field.h"

namespace agrimap::maize {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;

Eigen::Isometry3d motion(double t) {  // sensor at time t in the stamp's frame
  return Eigen::Translation3d(0.5 * t, 0.0, 0.0) *
         Eigen::AngleAxisd(1.658 * t, Eigen::Vector3d::UnitZ());
}

TEST(Deskew, PointsSeenDuringATurnGoBackToTheStampsFrame) {
  std::vector<Eigen::Vector3d> world;
  Cloud sweep;
  for (int i = 0; i < 100; ++i) {
    const double time = 0.001 * i;  // 0 .. 0.099 s
    const double a = 0.0628 * i;    // all around
    const Eigen::Vector3d w(5.0 * std::cos(a), 5.0 * std::sin(a), -1.0 + 0.02 * i);
    world.push_back(w);
    const Eigen::Vector3d seen = motion(time).inverse() * w;
    PointXYZIRT p{};
    p.x = static_cast<float>(seen.x()), p.y = static_cast<float>(seen.y());
    p.z = static_cast<float>(seen.z()), p.time = static_cast<float>(time);
    sweep.push_back(p);
  }
  Cloud skewed = sweep;
  const auto moved = deskew_sweep(&sweep, motion(0.1), 0.1);
  ASSERT_TRUE(moved.has_value());
  EXPECT_GT(*moved, 0.7);  // the last point had moved by 9.5 deg at 5 m and 5 cm
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const Eigen::Vector3d got(sweep[i].x, sweep[i].y, sweep[i].z);
    EXPECT_LT((got - world[i]).norm(), 1e-4) << i;
  }
  // Times that are not relative to the stamp (absolute seconds): nothing is moved.
  for (auto& p : skewed) p.time += 1.7e3f;
  const Cloud before = skewed;
  EXPECT_FALSE(deskew_sweep(&skewed, motion(0.1), 0.1).has_value());
  EXPECT_EQ(skewed[50].x, before[50].x);
  EXPECT_FALSE(deskew_sweep(&skewed, motion(0.1), 0.0).has_value());
}

// Through the pipeline: the wheel odometry's last motion (5 cm per 0.1 s along x) moves points
// fired 0.09 s after the stamp by 4.5 cm; with deskew off (the default) nothing is moved.
TEST(Deskew, ThePipelineUsesTheWheelMotionBetweenSweeps) {
  const auto field = testing::make_field({});
  std::vector<MemoryFrameSource::Frame> frames;
  for (int k = 0; k < 3; ++k) {
    auto cloud = std::make_shared<Cloud>();
    for (const auto& p : field.cloud) {
      PointXYZIRT q = p;
      q.x -= 0.05f * static_cast<float>(k);
      q.time = 0.09f;
      cloud->push_back(q);
    }
    PointCloudFrame f;
    f.stamp = 0.1 * k;
    f.frame_id = "rslidar";
    f.cloud = cloud;
    f.fields = {"x", "y", "z", "ring", "time"};
    Odometry od;
    od.stamp = f.stamp;
    od.position = {0.05 * k, 0.0, 0.0};
    frames.push_back({f.stamp, {{"cloud", Product::make(f, 0)}, {"odom", Product::make(od, 0)}}});
  }
  for (bool on : {true, false}) {
    pipeline::Session session(make_maize_loam_pipeline(),
                              std::make_shared<MemoryFrameSource>(frames));
    ASSERT_TRUE(session.set_params({{"deskew", on}, {"tilt", 0.0}}).empty());
    ASSERT_EQ(session.run().state, pipeline::RunState::kDone);
    const auto m = session.context().metrics();
    if (on) {
      ASSERT_TRUE(m.count("ground.deskew_max_m"));
      EXPECT_NEAR(m.at("ground.deskew_max_m"), 0.045, 1e-4);
    } else {
      EXPECT_FALSE(m.count("ground.deskew_max_m"));
    }
  }
}

}  // namespace
}  // namespace agrimap::maize
