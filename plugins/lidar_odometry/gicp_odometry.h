// Frame-to-frame GICP odometry: each sweep is aligned to the previous one, starting from the
// previous motion (constant velocity), and the relative poses are chained.
#pragma once

#include <memory>
#include <string>

#include "gicp.h"

namespace agrimap::lidar_odometry {

struct GicpState {
  XyzCloudPtr cloud;          // the last usable sweep, the next target (LiDAR frame)
  PreparedCloudPtr prepared;  // its covariances and kd-tree (own solver only)
  Eigen::Isometry3d T_odom_target = Eigen::Isometry3d::Identity();  // pose of `cloud`
  Eigen::Isometry3d T_odom_lidar = Eigen::Isometry3d::Identity();   // of the latest sweep
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();         // T_prev_cur, the prior
};
using GicpStatePtr = std::shared_ptr<const GicpState>;

struct GicpUpdate {
  GicpStatePtr state;
  GicpResult match;
  bool matched = false;  // false: the pose is the prior (first sweep, or a sweep unusable)
  std::string warning;   // why the prior was kept, empty otherwise
};

// One sweep (`scan`, downsampled, LiDAR frame) after `prev` (null for the first).
GicpUpdate gicp_odometry_step(const GicpStatePtr& prev, XyzCloudPtr scan, const GicpOptions& o);

}  // namespace agrimap::lidar_odometry
