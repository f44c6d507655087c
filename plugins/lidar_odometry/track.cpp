#include "track.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace agrimap::lidar_odometry {

TrackPtr append(const TrackPtr& prev, double stamp, const Eigen::Isometry3d& T_odom_lidar,
                XyzCloudPtr cloud) {
  auto t = prev ? std::make_shared<Track>(*prev) : std::make_shared<Track>();
  t->stamps.push_back(stamp);
  t->T_odom_lidar.push_back(T_odom_lidar);
  t->clouds.push_back(std::move(cloud));
  return t;
}

Eigen::Isometry3d rigid(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  out.translation() = T.translation();
  return out;
}

Eigen::Isometry3d base_to_sensor(const SensorOptions& o) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = o.height;
  T.linear() = Eigen::AngleAxisd(-o.tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return T;
}

Trajectory base_trajectory(const Track& track, const TrajectoryOptions& o) {
  const Eigen::Isometry3d X = base_to_sensor(o.sensor);
  Trajectory out;
  for (std::size_t i = 0; i < track.stamps.size(); ++i) {
    out.poses.push_back({track.stamps[i], X * track.T_odom_lidar[i] * X.inverse()});
  }
  return out;
}

PointCloudFrame map_cloud(const Track& track, const MapOptions& o) {
  const Eigen::Isometry3d X = base_to_sensor(o.sensor);
  XyzCloud all;
  for (std::size_t i = 0; i < track.clouds.size(); ++i) {
    if (!track.clouds[i]) continue;
    const Eigen::Isometry3f T = (X * track.T_odom_lidar[i]).cast<float>();
    for (const auto& p : *track.clouds[i]) {
      const Eigen::Vector3f q = T * p.getVector3fMap();
      all.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    }
  }
  const XyzCloud merged = voxel_downsample(all, o.voxel_size);
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(merged.size());
  for (const auto& p : merged) {
    PointXYZIRT q{};
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    cloud->push_back(q);
  }
  PointCloudFrame f;
  f.stamp = track.stamps.empty() ? 0.0 : track.stamps.back();
  f.frame_id = "map";
  f.cloud = std::move(cloud);
  f.fields = {"x", "y", "z"};
  return f;
}

XyzCloud voxel_downsample(const XyzCloud& in, double leaf) {
  if (leaf <= 0.0) return in;
  struct Sum {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    int n = 0;
  };
  std::unordered_map<std::uint64_t, Sum> voxels;
  voxels.reserve(in.size());
  std::vector<std::uint64_t> order;
  const double inv = 1.0 / leaf;
  for (const auto& p : in) {
    // 21 bits per axis: +-1e6 voxels, far beyond any sweep at centimetre leaves.
    auto cell = [&](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) +
                                        (1 << 20)) &
             0x1fffff;
    };
    const std::uint64_t key = cell(p.x) | cell(p.y) << 21 | cell(p.z) << 42;
    auto [it, fresh] = voxels.try_emplace(key);
    if (fresh) order.push_back(key);
    it->second.p += p.getVector3fMap().cast<double>();
    ++it->second.n;
  }
  XyzCloud out;
  out.reserve(order.size());
  for (const auto key : order) {
    const Sum& s = voxels[key];
    const Eigen::Vector3d c = s.p / s.n;
    out.push_back(pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                static_cast<float>(c.z())));
  }
  return out;
}

XyzCloud finite_in_range(const Cloud& in, double range_min, double range_max) {
  XyzCloud out;
  out.reserve(in.size());
  for (const auto& p : in) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
    if (r < range_min || r > range_max) continue;
    out.push_back(pcl::PointXYZ(p.x, p.y, p.z));
  }
  return out;
}

XyzCloud above_ground(const XyzCloud& in, const SensorOptions& sensor, double height) {
  const Eigen::Isometry3d T_base_lidar = base_to_sensor(sensor);
  XyzCloud out;
  out.reserve(in.size());
  for (const auto& p : in) {
    if ((T_base_lidar * p.getVector3fMap().cast<double>()).z() >= height) out.push_back(p);
  }
  return out;
}

std::string ground_cut_message(std::size_t removed, std::size_t of, double height) {
  std::ostringstream m;
  m << "ground cut: removed " << removed << " of " << of << " points (lower than " << height
    << " m above base_link; of the finite points in the range band)";
  return m.str();
}

}  // namespace agrimap::lidar_odometry
