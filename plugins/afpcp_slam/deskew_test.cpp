#include "deskew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cloud_stages.h"
#include "geometry2d.h"
#include "lidar.h"
#include "scene.h"

namespace agrimap::afpcp {
namespace {

// Sensor motion during the sweep: constant velocity 1 m/s forward, 0.5 rad/s, starting at
// `start` in the odometry frame (T_odom_base(t)).
Pose2 motion(const Pose2& start, double t) {
  return compose(start, Pose2{1.0 * t, 0.1 * t, 0.5 * t});
}

std::vector<Odometry> odometry(const Pose2& start, double t0, double from, double to) {
  std::vector<Odometry> out;
  for (double t = from; t <= to + 1e-9; t += 0.02) {
    const Pose2 p = motion(start, t);
    Odometry o;
    o.stamp = t0 + t;
    o.position = {p.x, p.y, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    out.push_back(o);
  }
  return out;
}

// A wall x = 4 m (y in -3 .. 3 m) in the base frame at the sweep start, measured point by point
// from the moving sensor over 0.1 s.
struct Sweep {
  Cloud measured;
  std::vector<Eigen::Vector2d> truth;  // in the start frame
};
Sweep wall_sweep(const Pose2& start) {
  Sweep s;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i / n;
    const Eigen::Vector2d w(4.0, -3.0 + 6.0 * i / (n - 1));
    // Pose of the sensor at t relative to the start frame.
    const Pose2 rel = compose(inverse(motion(start, 0.0)), motion(start, t));
    const Eigen::Vector2d p = transform(inverse(rel), w);
    PointXYZIRT q{};
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = 1.0f;
    q.time = static_cast<float>(t);
    s.measured.push_back(q);
    s.truth.push_back(w);
  }
  return s;
}

double max_error(const Cloud& c, const std::vector<Eigen::Vector2d>& truth) {
  double e = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    e = std::max(e, (Eigen::Vector2d(c.points[i].x, c.points[i].y) - truth[i]).norm());
  }
  return e;
}

TEST(Deskew, RemovesAKnownDistortionOfAWallWithinFiveMillimetres) {
  const Pose2 start{3.0, -2.0, 0.7};  // the odometry frame is arbitrary
  const double t0 = 100.0;
  const Sweep s = wall_sweep(start);
  EXPECT_GT(max_error(s.measured, s.truth), 0.1) << "the synthetic distortion is real";
  const OdometryTrack odom(odometry(start, t0, -0.04, 0.14));
  const DeskewResult r = deskew_cloud(s.measured, t0, 0.1, odom);
  EXPECT_TRUE(r.covered);
  EXPECT_TRUE(r.applied);
  EXPECT_TRUE(r.warning.empty());
  EXPECT_LT(max_error(r.cloud, s.truth), 0.005);
  EXPECT_FLOAT_EQ(r.cloud.points[10].z, 1.0f);
}

// The case that failed on agrisim: a whole 16-ring sweep of the simulator's spinning LiDAR,
// every firing at the sensor pose of its own time, through the ROI (sensor frame -> base
// frame) and deskew with 50 Hz odometry of the true motion. After deskew every point must lie
// on a wall of the box room seen from the sweep-start pose.
struct RoomSweep {
  Cloud base;          // ROI output: base frame at firing time, time since the sweep start
  OdometryTrack odom;  // T_odom_base of the true motion
  Pose2 start;         // true pose at the sweep start (odom = map frame)
  double t0 = 50.0;    // [s] sweep start
};

RoomSweep room_sweep(double v, double w) {
  agrisim::Scene scene;
  const float h = 2.5f;
  scene.add_box({-6.1f, -4.1f, 0}, {6.1f, -4.0f, h}, agrisim::Cls::kWall, 1);
  scene.add_box({-6.1f, 4.0f, 0}, {6.1f, 4.1f, h}, agrisim::Cls::kWall, 2);
  scene.add_box({-6.1f, -4.1f, 0}, {-6.0f, 4.1f, h}, agrisim::Cls::kWall, 3);
  scene.add_box({6.0f, -4.1f, 0}, {6.1f, 4.1f, h}, agrisim::Cls::kWall, 4);
  scene.commit();
  RoomSweep r;
  const Pose2 origin{-1.0, 0.5, 0.3};
  auto truth = [&](double t) { return compose(origin, Pose2{v * t, 0.0, w * t}); };
  std::vector<Odometry> msgs;
  for (int k = -5; k <= 15; ++k) {
    const double t = 0.02 * k;
    const Pose2 p = truth(t);
    Odometry o;
    o.stamp = r.t0 + t;
    o.position = {p.x, p.y, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    msgs.push_back(o);
  }
  r.odom = OdometryTrack(msgs);
  r.start = truth(0.0);
  agrisim::LidarConfig lidar;
  lidar.range_noise = 0.0;
  const agrisim::SensorPoseFn pose = [&](double t) {
    const Pose2 p = truth(t);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).matrix();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x), static_cast<float>(p.y), 0.75f);
    return T;
  };
  std::mt19937_64 rng(1);
  const Cloud sensor = agrisim::sweep(scene, lidar, pose, 0.0, rng);
  const RoiOptions roi;  // 0.75 m sensor height, 0.5-1.5 m band, 0.2-15 m, all rings
  r.base = apply_roi(sensor, roi).cloud;
  return r;
}

// Largest distance of a point (base frame at the sweep start) to the room's walls [m].
double worst_wall_distance(const Cloud& c, const Pose2& start) {
  double worst = 0.0;
  for (const auto& p : c.points) {
    const Eigen::Vector2d w = transform(start, Eigen::Vector2d(p.x, p.y));
    const double d = std::min({std::abs(w.x() - 6.0), std::abs(w.x() + 6.0), std::abs(w.y() - 4.0),
                               std::abs(w.y() + 4.0)});
    worst = std::max(worst, d);
  }
  return worst;
}

TEST(Deskew, PutsASimulatedSixteenRingSweepBackOnTheWalls) {
  for (const auto& [v, w] : {std::pair{0.6, 0.0}, std::pair{0.6, 0.5}, std::pair{0.2, -0.3}}) {
    const RoomSweep s = room_sweep(v, w);
    ASSERT_GT(s.base.size(), 1000u);
    const double before = worst_wall_distance(s.base, s.start);
    const DeskewResult r = deskew_cloud(s.base, s.t0, 0.1, s.odom);
    EXPECT_TRUE(r.covered);
    EXPECT_TRUE(r.warning.empty()) << r.warning;
    EXPECT_GT(before, 0.5 * v * 0.1) << "v " << v << " w " << w << ": the distortion is real";
    EXPECT_LT(worst_wall_distance(r.cloud, s.start), 0.003) << "v " << v << " w " << w;
  }
}

TEST(Deskew, WarnsWhenOdometryDoesNotCoverTheSweep) {
  const Pose2 start{};
  const Sweep s = wall_sweep(start);
  const OdometryTrack odom(odometry(start, 0.0, 0.0, 0.04));  // ends mid-sweep
  const DeskewResult r = deskew_cloud(s.measured, 0.0, 0.1, odom);
  EXPECT_FALSE(r.covered);
  EXPECT_NE(r.warning.find("does not cover"), std::string::npos) << r.warning;
  // Constant velocity: the extrapolation is still exact.
  EXPECT_LT(max_error(r.cloud, s.truth), 0.005);
  const DeskewResult none = deskew_cloud(s.measured, 0.0, 0.1, OdometryTrack{});
  EXPECT_FALSE(none.applied);
  EXPECT_FALSE(none.warning.empty());
}

TEST(OdometryTrack, InterpolatesLinearlyAcrossTheYawWrap) {
  Odometry a, b;
  a.stamp = 0.0, b.stamp = 1.0;
  a.position = {0, 0, 0}, b.position = {2, 4, 0};
  a.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()));
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-3.0, Eigen::Vector3d::UnitZ()));
  const OdometryTrack t({b, a});
  const Pose2 m = *t.at(0.5);
  EXPECT_NEAR(m.x, 1.0, 1e-12);
  EXPECT_NEAR(m.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(m.yaw), M_PI, 1e-9);
}

}  // namespace
}  // namespace agrimap::afpcp
