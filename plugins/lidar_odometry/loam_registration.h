// LOAM's registration (Zhang & Singh 2014, Sec. V-B/VI, eqs. 2-3): edge points against lines
// and planar points against planes of a target, both found among the 5 nearest target points
// by PCA as A-LOAM's mapping does, solved with Ceres (EigenQuaternionManifold, Huber loss)
// with the correspondences renewed between solves.
#pragma once

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>
#include <memory>

#include "track.h"

namespace agrimap::lidar_odometry {

struct RegistrationOptions {
  int rounds = 2;                // correspondence searches (A-LOAM: 2)
  int iterations = 10;           // Ceres iterations per round
  double max_distance = 1.0;     // [m] farthest of the 5 neighbours of a correspondence
  double huber = 0.1;            // [m] Huber loss scale
  int min_correspondences = 20;  // fewer: the registration keeps the prior
};

// Target features with their kd-trees (target frame).
struct FeatureTarget {
  XyzCloud::ConstPtr edges, planes;
  pcl::KdTreeFLANN<pcl::PointXYZ> edge_tree, plane_tree;
};
std::shared_ptr<const FeatureTarget> make_target(XyzCloud::ConstPtr edges,
                                                 XyzCloud::ConstPtr planes);

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  int edge_matches = 0, plane_matches = 0;  // of the last round
  double final_cost = 0.0;
  bool ok = false;  // enough correspondences and a finite solution
};

RegistrationResult register_features(const XyzCloud& edges, const XyzCloud& planes,
                                     const FeatureTarget& target, const Eigen::Isometry3d& guess,
                                     const RegistrationOptions& o);

}  // namespace agrimap::lidar_odometry
