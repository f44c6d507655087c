// The only translation unit that instantiates PCL's GICP (pcl::PointXYZ, precompiled by PCL).
#include <pcl/registration/gicp.h>

#include <cmath>

#include "gicp.h"

namespace agrimap::lidar_odometry {

namespace {
// PCL keeps the iteration count protected.
class PclGicp : public pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  int iterations() const { return nr_iterations_; }
};
}  // namespace

GicpResult align_pcl(const XyzCloud::ConstPtr& source, const XyzCloud::ConstPtr& target,
                     const Eigen::Isometry3d& guess, const GicpOptions& o) {
  PclGicp gicp;
  gicp.setInputSource(source);
  gicp.setInputTarget(target);
  gicp.setMaxCorrespondenceDistance(o.max_correspondence_distance);
  gicp.setMaximumIterations(o.max_iterations);
  gicp.setTransformationEpsilon(o.transformation_epsilon);
  gicp.setCorrespondenceRandomness(o.covariance_neighbours);
  XyzCloud aligned;
  gicp.align(aligned, guess.matrix().cast<float>());
  GicpResult r;
  r.T_target_source.matrix() = gicp.getFinalTransformation().cast<double>();
  r.T_target_source.linear() =
      Eigen::Quaterniond(r.T_target_source.rotation()).normalized().toRotationMatrix();
  r.converged = gicp.hasConverged();
  r.iterations = gicp.iterations();
  r.rmse = std::sqrt(gicp.getFitnessScore(o.max_correspondence_distance));
  // PCL does not report its correspondence count: left 0.
  return r;
}

}  // namespace agrimap::lidar_odometry
