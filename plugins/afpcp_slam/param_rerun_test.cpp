// Every parameter of the three pipelines re-runs exactly the steps that read it (their config
// slice holds one of its members) and those downstream, on a few frames of the test room.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/testing/param_rerun_check.h"
#include "pipelines.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;
using pipeline::ProductList;

constexpr int kFrames = 3;
constexpr int kBeams = 180;

Pose2 pose_at(double t) { return {-1.0 + 0.5 * t, 0.2 * t, 0.1 * t}; }  // [m, rad]

// Odometry (exact) every 0.05 s over the frame's deskew window.
Product odometry_around(double stamp) {
  ProductList list;
  for (double t = stamp - 0.1; t <= stamp + 0.25 + 1e-9; t += 0.05) {
    const Pose2 p = pose_at(t);
    Odometry o;
    o.stamp = t;
    o.position = {p.x, p.y, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    list.items.push_back(Product::make(o, 0));
  }
  return Product::make(list, 0);
}

// The room's scan from `pose` as three rings (sensor frame, 0.75 m above the floor: the rings
// lie at 0.55, 0.75 and 1.05 m, inside the height band) with per-point times over 0.1 s.
PointCloudFrame cloud_of_room(const Pose2& pose, double stamp) {
  const LaserScan scan = testing::scan_of_room(pose, stamp, kBeams);
  auto cloud = std::make_shared<Cloud>();
  const float z[3] = {-0.2f, 0.0f, 0.3f};
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i], a = scan.angle(i);
    if (!std::isfinite(r)) continue;
    for (int ring = 0; ring < 3; ++ring) {
      PointXYZIRT p{};
      p.x = static_cast<float>(r * std::cos(a));
      p.y = static_cast<float>(r * std::sin(a));
      p.z = z[ring];
      p.intensity = 1.0f;
      p.ring = static_cast<std::uint16_t>(ring);
      p.time = static_cast<float>(0.1 * static_cast<double>(i) / kBeams);
      cloud->push_back(p);
    }
  }
  PointCloudFrame f;
  f.stamp = stamp;
  f.frame_id = "lidar";
  f.cloud = cloud;
  f.fields = {"x", "y", "z", "intensity", "ring", "time"};
  return f;
}

std::shared_ptr<pipeline::FrameSource> cloud_source() {
  std::vector<MemoryFrameSource::Frame> frames;
  for (int k = 0; k < kFrames; ++k) {
    const double t = 0.1 * k;
    frames.push_back({t,
                      {{"cloud", Product::make(cloud_of_room(pose_at(t), t), 0)},
                       {"odom", odometry_around(t)}}});
  }
  return std::make_shared<MemoryFrameSource>(frames);
}

std::shared_ptr<pipeline::FrameSource> scan_source() {
  std::vector<MemoryFrameSource::Frame> frames;
  for (int k = 0; k < kFrames; ++k) {
    const double t = 0.1 * k;
    frames.push_back(
        {t, {{"scan", Product::make(testing::scan_of_room(pose_at(t), t, kBeams), 0)}}});
  }
  return std::make_shared<MemoryFrameSource>(frames);
}

struct Case {
  std::shared_ptr<const pipeline::PipelineDef> (*make)();
  std::shared_ptr<pipeline::FrameSource> (*source)();
};

class ParamRerun : public ::testing::TestWithParam<Case> {};

TEST_P(ParamRerun, EachParameterReRunsExactlyTheStepsReadingItAndThoseDownstream) {
  const auto def = GetParam().make();
  EXPECT_EQ(def->declaration_errors, std::vector<std::string>{});
  EXPECT_EQ(pipeline::testing::param_rerun_mismatches(def, GetParam().source),
            std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(AllPipelines, ParamRerun,
                         ::testing::Values(Case{make_afpcp_pipeline, cloud_source},
                                           Case{make_cartographer2d_pipeline, cloud_source},
                                           Case{make_scan_pipeline, scan_source}));

// The parameters whose hand-typed steps were wrong before the steps' slices said it.
TEST(DerivedAffects, SharedParametersAffectEveryStepThatReadsThem) {
  const auto def = make_afpcp_pipeline();
  using Ids = std::vector<std::string>;
  EXPECT_EQ(def->find_param("range_min")->affects, (Ids{"roi", "projection", "local_slam"}));
  EXPECT_EQ(def->find_param("range_max")->affects, (Ids{"roi", "projection", "local_slam"}));
  EXPECT_EQ(def->find_param("scan_time")->affects, (Ids{"deskew", "projection"}));
  EXPECT_EQ(def->find_param("ceres_occupied_weight")->affects, (Ids{"local_slam", "global_slam"}));
  EXPECT_EQ(def->find_param("ceres_iterations")->affects, (Ids{"local_slam", "global_slam"}));
  EXPECT_EQ(make_scan_pipeline()->find_param("range_max")->affects, (Ids{"local_slam"}));
  EXPECT_EQ(make_scan_pipeline()->find_param("scan_time"), nullptr);
}

}  // namespace
}  // namespace agrimap::afpcp
