#include "gicp_odometry.h"

namespace agrimap::lidar_odometry {

GicpUpdate gicp_odometry_step(const GicpStatePtr& prev, XyzCloudPtr scan, const GicpOptions& o) {
  GicpUpdate up;
  auto next = prev ? std::make_shared<GicpState>(*prev) : std::make_shared<GicpState>();
  up.state = next;
  const std::size_t n = scan ? scan->size() : 0;
  if (n < static_cast<std::size_t>(o.min_points)) {
    up.warning = "sweep with " + std::to_string(n) + " usable points (fewer than min_points " +
                 std::to_string(o.min_points) + "): pose from the constant-velocity prior";
    next->T_odom_lidar = rigid(next->T_odom_lidar * next->motion);
    return up;
  }
  PreparedCloudPtr prepared;
  if (o.solver == GicpSolver::kOwn) prepared = prepare_cloud(scan, o.covariance_neighbours);
  const bool has_target = prev && prev->cloud && (o.solver == GicpSolver::kPcl || prev->prepared);
  // The prediction; the target is the last usable sweep, which may lie several sweeps back.
  const Eigen::Isometry3d predicted = rigid(next->T_odom_lidar * next->motion);
  if (has_target) {
    const Eigen::Isometry3d guess = prev->T_odom_target.inverse() * predicted;
    up.match = o.solver == GicpSolver::kOwn ? align_own(*prepared, *prev->prepared, guess, o)
                                            : align_pcl(scan, prev->cloud, guess, o);
    // A match farther from the prediction than twice the correspondence gate (or 30 deg) is
    // a jump, not a registration.
    const Eigen::Isometry3d change = guess.inverse() * up.match.T_target_source;
    const bool usable =
        change.matrix().allFinite() &&
        change.translation().norm() <= 2.0 * o.max_correspondence_distance &&
        Eigen::AngleAxisd(change.rotation()).angle() <= 30.0 * 3.14159265358979323846 / 180.0 &&
        (o.solver == GicpSolver::kPcl ||
         up.match.correspondences >= static_cast<std::size_t>(o.min_points));
    if (usable) {
      up.matched = true;
      const Eigen::Isometry3d T = rigid(prev->T_odom_target * up.match.T_target_source);
      next->motion = rigid(next->T_odom_lidar.inverse() * T);
      next->T_odom_lidar = T;
    } else {
      up.warning = "GICP result rejected (" + std::to_string(up.match.correspondences) +
                   " correspondences, or a jump from the prediction): pose from the "
                   "constant-velocity prior";
      next->T_odom_lidar = predicted;
    }
  } else if (prev) {
    next->T_odom_lidar = predicted;  // no target yet (every earlier sweep was unusable)
  }
  next->T_odom_target = next->T_odom_lidar;
  next->cloud = std::move(scan);
  next->prepared = std::move(prepared);
  return up;
}

}  // namespace agrimap::lidar_odometry
