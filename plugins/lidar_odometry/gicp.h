// Generalized ICP (Segal, Haehnel, Thrun 2009): point-to-point correspondences weighted by
// the plane-like covariances of both clouds, cost sum d^T (C_t + R C_s R^T)^-1 d (eq. 2).
// Two solvers on the same options: PCL's GeneralizedIterativeClosestPoint (the reference)
// and our own (kd-tree covariances and correspondences in parallel with TBB, Gauss-Newton on
// SE(3)), which keeps a prepared cloud's covariances for the next frame.
#pragma once

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "track.h"

namespace agrimap::lidar_odometry {

enum class GicpSolver { kPcl, kOwn };  // the parameter's choices "pcl", "own"

struct GicpOptions {
  GicpSolver solver = GicpSolver::kOwn;
  double max_correspondence_distance = 1.0;  // [m] pairs farther apart are ignored
  int max_iterations = 30;                   // outer iterations (correspondences renewed)
  double transformation_epsilon = 1e-4;      // [m, rad] stop when an update is smaller
  int covariance_neighbours = 20;            // k nearest points per covariance
  int min_points = 50;                       // fewer points in a sweep: keep the prior
};

// A cloud with its kd-tree and per-point covariances (plane-regularised: eigenvalues 1, 1,
// 1e-3 along the local normal, Segal et al. Sec. 3.2), built once per sweep.
struct PreparedCloud {
  XyzCloud::ConstPtr cloud;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  std::vector<Eigen::Matrix3d> covariances;
};
using PreparedCloudPtr = std::shared_ptr<const PreparedCloud>;
PreparedCloudPtr prepare_cloud(XyzCloud::ConstPtr cloud, int neighbours);

struct GicpResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  int iterations = 0;
  std::size_t correspondences = 0;  // of the last iteration
  double rmse = 0.0;                // [m] of the last iteration's correspondences
};

// Aligns `source` to `target` starting from `guess` (T_target_source).
GicpResult align_pcl(const XyzCloud::ConstPtr& source, const XyzCloud::ConstPtr& target,
                     const Eigen::Isometry3d& guess, const GicpOptions& o);
GicpResult align_own(const PreparedCloud& source, const PreparedCloud& target,
                     const Eigen::Isometry3d& guess, const GicpOptions& o);

}  // namespace agrimap::lidar_odometry
