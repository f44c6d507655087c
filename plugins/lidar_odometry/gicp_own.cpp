// Our GICP: covariances from the k nearest neighbours (PCL's kd-tree), correspondences and
// the Gauss-Newton normal equations accumulated in parallel with TBB (deterministic reduce,
// so reruns give the same bytes).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "gicp.h"

namespace agrimap::lidar_odometry {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Covariance of the neighbours with its eigenvalues replaced by 1, 1, 1e-3 (a plane).
Eigen::Matrix3d plane_covariance(const XyzCloud& cloud, const pcl::Indices& nn) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto i : nn)
    mean += cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
  mean /= static_cast<double>(nn.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto i : nn) {
    const Eigen::Vector3d d =
        cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - mean;
    c += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  const Eigen::Vector3d values(1e-3, 1.0, 1.0);  // ascending: the normal has the smallest
  return es.eigenvectors() * values.asDiagonal() * es.eigenvectors().transpose();
}

struct Normal {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  double sq = 0.0;  // sum of squared Euclidean distances [m^2]
  std::size_t n = 0;
  void add(const Normal& o) {
    H += o.H;
    b += o.b;
    sq += o.sq;
    n += o.n;
  }
};

// Normal equations of the right perturbation T exp(delta), delta = (omega, v):
// e = t - T s, de/domega = R [s]x, de/dv = -R, weight (C_t + R C_s R^T)^-1 (Segal eq. 2).
Normal linearise(const PreparedCloud& src, const PreparedCloud& tgt, const Eigen::Isometry3d& T,
                 double max_sq) {
  const Eigen::Matrix3d R = T.rotation();
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, src.cloud->size(), 512), Normal{},
      [&](const tbb::blocked_range<std::size_t>& range, Normal acc) {
        pcl::Indices nn(1);
        std::vector<float> d2(1);
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Eigen::Vector3d s = (*src.cloud)[i].getVector3fMap().cast<double>();
          const Eigen::Vector3d p = T * s;
          if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 1e6) continue;  // no NaN queries
          pcl::PointXYZ q(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
          if (tgt.tree.nearestKSearch(q, 1, nn, d2) < 1 || d2[0] > max_sq) continue;
          const auto j = static_cast<std::size_t>(nn[0]);
          const Eigen::Vector3d e = (*tgt.cloud)[j].getVector3fMap().cast<double>() - p;
          const Eigen::Matrix3d W =
              (tgt.covariances[j] + R * src.covariances[i] * R.transpose()).inverse();
          Eigen::Matrix<double, 3, 6> J;
          J.leftCols<3>() = R * skew(s);
          J.rightCols<3>() = -R;
          const Eigen::Matrix<double, 6, 3> JtW = J.transpose() * W;
          acc.H += JtW * J;
          acc.b += JtW * e;
          acc.sq += e.squaredNorm();
          ++acc.n;
        }
        return acc;
      },
      [](Normal a, const Normal& b) {
        a.add(b);
        return a;
      });
}

}  // namespace

PreparedCloudPtr prepare_cloud(XyzCloud::ConstPtr cloud, int neighbours) {
  auto p = std::make_shared<PreparedCloud>();
  p->cloud = std::move(cloud);
  p->covariances.assign(p->cloud->size(), Eigen::Matrix3d::Identity());
  if (p->cloud->empty()) return p;
  p->tree.setInputCloud(p->cloud);
  const int k = std::min<int>(neighbours, static_cast<int>(p->cloud->size()));
  if (k < 3) return p;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, p->cloud->size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      pcl::Indices nn;
                      std::vector<float> d2;
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        if (p->tree.nearestKSearch((*p->cloud)[i], k, nn, d2) >= 3) {
                          p->covariances[i] = plane_covariance(*p->cloud, nn);
                        }
                      }
                    });
  return p;
}

GicpResult align_own(const PreparedCloud& source, const PreparedCloud& target,
                     const Eigen::Isometry3d& guess, const GicpOptions& o) {
  GicpResult r;
  r.T_target_source = guess;
  if (source.cloud->empty() || target.cloud->empty()) return r;
  const double max_sq = o.max_correspondence_distance * o.max_correspondence_distance;
  for (r.iterations = 1; r.iterations <= o.max_iterations; ++r.iterations) {
    const Normal ne = linearise(source, target, r.T_target_source, max_sq);
    r.correspondences = ne.n;
    r.rmse = ne.n ? std::sqrt(ne.sq / static_cast<double>(ne.n)) : 0.0;
    if (ne.n < 6) break;
    Eigen::Matrix<double, 6, 1> delta = ne.H.ldlt().solve(-ne.b);
    if (!delta.allFinite()) break;
    // A trust region: steps of at most 0.2 m and 0.1 rad, so that a weakly constrained
    // direction (a field's rows) cannot overshoot into other correspondences.
    const double scale = std::min({1.0, 0.2 / std::max(delta.tail<3>().norm(), 1e-12),
                                   0.1 / std::max(delta.head<3>().norm(), 1e-12)});
    delta *= scale;
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d w = delta.head<3>();
    if (w.norm() > 0.0) step.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).matrix();
    step.translation() = delta.tail<3>();
    r.T_target_source = rigid(r.T_target_source * step);
    if (delta.head<3>().norm() < o.transformation_epsilon &&
        delta.tail<3>().norm() < o.transformation_epsilon) {
      r.converged = true;
      break;
    }
  }
  r.iterations = std::min(r.iterations, o.max_iterations);
  return r;
}

}  // namespace agrimap::lidar_odometry
