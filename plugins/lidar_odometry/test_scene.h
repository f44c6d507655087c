// Tests' synthetic scene: a 20 x 12 x 3 m room (floor, walls, ceiling) with six poles,
// ray-cast by a 16-ring LiDAR (-15..+15 deg, 0.5 deg azimuth) from any 6-DoF pose.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>

#include "model/cloud.h"
#include "pipeline/frame_source.h"
#include "track.h"

namespace agrimap::lidar_odometry::testing {

// Distance along the unit ray o + t d to the first surface, or infinity.
inline double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  auto plane = [&](int axis, double at) {
    if (std::abs(d[axis]) < 1e-12) return;
    const double t = (at - o[axis]) / d[axis];
    if (t > 1e-6) best = std::min(best, t);
  };
  plane(0, -10.0);
  plane(0, 10.0);
  plane(1, -6.0);
  plane(1, 6.0);
  plane(2, 0.0);
  plane(2, 3.0);
  const double poles[6][2] = {{3, 2}, {-4, 3}, {6, -3}, {-2, -4}, {0, 4.5}, {-7, -1}};
  for (const auto& c : poles) {  // radius 0.15 m, floor to ceiling
    const double ox = o.x() - c[0], oy = o.y() - c[1];
    const double a = d.x() * d.x() + d.y() * d.y(), b = 2 * (ox * d.x() + oy * d.y()),
                 cc = ox * ox + oy * oy - 0.15 * 0.15;
    const double disc = b * b - 4 * a * cc;
    if (a < 1e-12 || disc < 0) continue;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    if (t > 1e-6) best = std::min(best, t);
  }
  return best;
}

// A LiDAR-frame sweep of `cloud` with every field of the point type.
inline PointCloudFrame frame_of(std::shared_ptr<const Cloud> cloud, double stamp) {
  PointCloudFrame f;
  f.stamp = stamp;
  f.frame_id = "lidar";
  f.cloud = std::move(cloud);
  f.fields = {"x", "y", "z", "intensity", "ring", "time"};
  return f;
}

// One sweep from T_room_lidar, LiDAR frame, fields x y z intensity ring time.
inline PointCloudFrame sweep(const Eigen::Isometry3d& T_room_lidar, double stamp) {
  auto cloud = std::make_shared<Cloud>();
  const double deg = 3.14159265358979323846 / 180.0;
  for (int a = 0; a < 720; ++a) {
    for (int ring = 0; ring < 16; ++ring) {
      const double az = a * 0.5 * deg, el = (-15.0 + 2.0 * ring) * deg;
      const Eigen::Vector3d ds(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
      const double t = cast(T_room_lidar.translation(), T_room_lidar.rotation() * ds);
      if (!std::isfinite(t) || t > 100.0) continue;
      PointXYZIRT p{};
      const Eigen::Vector3f q = (t * ds).cast<float>();
      p.x = q.x();
      p.y = q.y();
      p.z = q.z();
      p.intensity = 1.0f;
      p.ring = static_cast<std::uint16_t>(ring);
      p.time = static_cast<float>(0.1 * a / 720.0);
      cloud->push_back(p);
    }
  }
  return frame_of(cloud, stamp);
}

// T_room_lidar at time t [s]: 0.5 m/s forward with a slow yaw, bobbing in z, roll and pitch.
inline Eigen::Isometry3d pose_at(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(-3.0 + 0.5 * t, 0.1 * t, 1.2 + 0.02 * std::sin(3 * t));
  T.linear() = (Eigen::AngleAxisd(0.1 * t, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.02 * std::sin(2 * t), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.01 * std::cos(2 * t), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// The sweep's points without ring and time, as the GICP pipeline sees them.
inline XyzCloud::Ptr xyz(const PointCloudFrame& f) {
  auto out = std::make_shared<XyzCloud>();
  for (const auto& p : *f.cloud) out->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  return out;
}

// `frames` sweeps 0.1 s apart along pose_at().
inline std::shared_ptr<pipeline::FrameSource> room_source(int frames) {
  std::vector<pipeline::MemoryFrameSource::Frame> out;
  for (int k = 0; k < frames; ++k) {
    const double t = 0.1 * k;
    out.push_back({t, {{"cloud", pipeline::Product::make(sweep(pose_at(t), t), 0)}}});
  }
  return std::make_shared<pipeline::MemoryFrameSource>(out);
}

}  // namespace agrimap::lidar_odometry::testing
