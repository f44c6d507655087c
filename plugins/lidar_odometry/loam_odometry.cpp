#include "loam_odometry.h"

namespace agrimap::lidar_odometry {

namespace {

XyzCloud transformed(const XyzCloud& in, const Eigen::Isometry3d& T) {
  XyzCloud out;
  out.reserve(in.size());
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (const auto& p : in) {
    const Eigen::Vector3f q = Tf * p.getVector3fMap();
    out.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return out;
}

std::string prior_warning(const RegistrationResult& r, const char* stage) {
  return std::string(stage) + " found " + std::to_string(r.edge_matches) + " edge and " +
         std::to_string(r.plane_matches) + " plane correspondences: pose from the prior";
}

}  // namespace

OdometryUpdate scan_to_scan(const ScanToScanStatePtr& prev, const LoamFeatures& f,
                            const ScanToScanOptions& o, ScanToScanStatePtr* next) {
  auto s = prev ? std::make_shared<ScanToScanState>(*prev) : std::make_shared<ScanToScanState>();
  OdometryUpdate up;
  const Eigen::Isometry3d predicted = rigid(s->T_odom_lidar * s->motion);
  if (!f.usable()) {
    up.warning = (f.warning.empty() ? std::string("no features") : f.warning) +
                 ": pose from the constant-velocity prior";
    s->T_odom_lidar = predicted;
  } else if (prev && prev->last) {
    // The target is the last usable sweep, which may lie several sweeps back.
    const Eigen::Isometry3d guess = prev->T_odom_last.inverse() * predicted;
    up.match = register_features(*f.sharp, *f.flat, *prev->last, guess, o.registration);
    if (up.match.ok) {
      up.matched = true;
      const Eigen::Isometry3d T = rigid(prev->T_odom_last * up.match.T_target_source);
      s->motion = rigid(s->T_odom_lidar.inverse() * T);
      s->T_odom_lidar = T;
    } else {
      up.warning = prior_warning(up.match, "scan-to-scan matching");
      s->T_odom_lidar = predicted;
    }
  } else if (prev) {
    s->T_odom_lidar = predicted;
  }
  if (f.usable()) {
    s->last = make_target(f.less_sharp, f.less_flat);
    s->T_odom_last = s->T_odom_lidar;
  }
  up.T = s->T_odom_lidar;
  *next = s;
  return up;
}

OdometryUpdate map_sweep(const MappingStatePtr& prev, const LoamFeatures& f,
                         const Eigen::Isometry3d& T_odom_lidar, const MappingOptions& o,
                         MappingStatePtr* next) {
  auto s = prev ? std::make_shared<MappingState>(*prev) : std::make_shared<MappingState>();
  OdometryUpdate up;
  Eigen::Isometry3d T = rigid(s->T_map_odom * T_odom_lidar);
  const bool due = !prev || ++s->since >= o.every;
  if (due && f.usable()) {
    s->since = 0;
    if (!s->window.empty()) {
      XyzCloud edges, planes;
      for (const auto& [e, p] : s->window) {
        edges += *e;
        planes += *p;
      }
      auto target =
          make_target(std::make_shared<XyzCloud>(voxel_downsample(edges, o.edge_voxel)),
                      std::make_shared<XyzCloud>(voxel_downsample(planes, o.plane_voxel)));
      up.match = register_features(*f.less_sharp, *f.less_flat, *target, T, o.registration);
      if (up.match.ok) {
        up.matched = true;
        T = up.match.T_target_source;
        s->T_map_odom = rigid(T * T_odom_lidar.inverse());
      } else {
        up.warning = prior_warning(up.match, "scan-to-map matching");
      }
    }
    s->window.emplace_back(std::make_shared<XyzCloud>(transformed(*f.less_sharp, T)),
                           std::make_shared<XyzCloud>(transformed(*f.less_flat, T)));
    while (static_cast<int>(s->window.size()) > o.window) s->window.pop_front();
  }
  up.T = T;
  *next = s;
  return up;
}

}  // namespace agrimap::lidar_odometry
