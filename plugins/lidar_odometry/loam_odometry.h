// A-LOAM's two stages: scan-to-scan odometry (edges against the last sweep's less-sharp
// points, planar points against its less-flat points, prior = the previous motion) and
// scan-to-map mapping, which refines the pose against a local map of the last sweeps'
// features every `every` sweeps and corrects the odometry drift (T_map_odom).
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "loam_features.h"
#include "loam_registration.h"

namespace agrimap::lidar_odometry {

struct ScanToScanOptions {
  RegistrationOptions registration{2, 4, 1.0, 0.1, 20};  // A-LOAM: 2 rounds x 4 iterations
};

struct ScanToScanState {
  std::shared_ptr<const FeatureTarget> last;  // the last usable sweep's features (LiDAR frame)
  Eigen::Isometry3d T_odom_last = Eigen::Isometry3d::Identity();  // pose of `last`
  Eigen::Isometry3d T_odom_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // T_prev_cur, the prior
};
using ScanToScanStatePtr = std::shared_ptr<const ScanToScanState>;

struct OdometryUpdate {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // the new pose
  RegistrationResult match;
  bool matched = false;
  std::string warning;  // why the prior was kept
};

// One sweep after `prev` (null for the first); the new state goes into `next`.
OdometryUpdate scan_to_scan(const ScanToScanStatePtr& prev, const LoamFeatures& f,
                            const ScanToScanOptions& o, ScanToScanStatePtr* next);

struct MappingOptions {
  int every = 1;             // map every n-th sweep (A-LOAM: every sweep, at a lower rate)
  int window = 30;           // mapped sweeps in the local map
  double edge_voxel = 0.2;   // [m] voxel of the local map's edges (A-LOAM: 0.4)
  double plane_voxel = 0.4;  // [m] voxel of its planes (A-LOAM: 0.8)
  RegistrationOptions registration{2, 10, 1.0, 0.1, 20};  // A-LOAM: 2 rounds x 10 iterations
};

struct MappingState {
  std::deque<std::pair<XyzCloudPtr, XyzCloudPtr>> window;  // mapped edges, planes (map frame)
  Eigen::Isometry3d T_map_odom = Eigen::Isometry3d::Identity();
  int since = 0;  // sweeps since the last mapping
};
using MappingStatePtr = std::shared_ptr<const MappingState>;

// T_map_lidar of a sweep with odometry pose `T_odom_lidar`, refined when it is mapped.
OdometryUpdate map_sweep(const MappingStatePtr& prev, const LoamFeatures& f,
                         const Eigen::Isometry3d& T_odom_lidar, const MappingOptions& o,
                         MappingStatePtr* next);

}  // namespace agrimap::lidar_odometry
