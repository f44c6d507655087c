#include "loam_registration.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace agrimap::lidar_odometry {

namespace {

// Distance of q p + t from the line through a and b, as a 3-vector (A-LOAM's LidarEdgeFactor).
struct EdgeResidual {
  Eigen::Vector3d p, a, b;
  template <class T>
  bool operator()(const T* q, const T* t, T* r) const {
    const Eigen::Quaternion<T> rot(q[3], q[0], q[1], q[2]);  // Ceres' x y z w storage
    const Eigen::Matrix<T, 3, 1> x =
        rot * p.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
    const Eigen::Matrix<T, 3, 1> c = (x - a.cast<T>()).cross(x - b.cast<T>());
    const T len = T((a - b).norm());
    for (int i = 0; i < 3; ++i) r[i] = c[i] / len;
    return true;
  }
};

// Signed distance of q p + t from the plane n.x + d = 0 (|n| = 1).
struct PlaneResidual {
  Eigen::Vector3d p, n;
  double d;
  template <class T>
  bool operator()(const T* q, const T* t, T* r) const {
    const Eigen::Quaternion<T> rot(q[3], q[0], q[1], q[2]);
    const Eigen::Matrix<T, 3, 1> x =
        rot * p.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
    r[0] = n.cast<T>().dot(x) + T(d);
    return true;
  }
};

Eigen::Vector3d vec(const pcl::PointXYZ& p) { return p.getVector3fMap().cast<double>(); }

// The 5 nearest target points within max_distance, or false.
bool neighbours(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const XyzCloud& cloud,
                const Eigen::Vector3d& x, double max_distance, std::vector<Eigen::Vector3d>& out) {
  if (cloud.size() < 5 || !x.allFinite() || x.cwiseAbs().maxCoeff() > 1e6) return false;
  pcl::Indices nn;
  std::vector<float> d2;
  const pcl::PointXYZ q(static_cast<float>(x.x()), static_cast<float>(x.y()),
                        static_cast<float>(x.z()));
  if (tree.nearestKSearch(q, 5, nn, d2) < 5 || d2[4] > max_distance * max_distance) return false;
  out.clear();
  for (const auto i : nn) out.push_back(vec(cloud[static_cast<std::size_t>(i)]));
  return true;
}

}  // namespace

std::shared_ptr<const FeatureTarget> make_target(XyzCloud::ConstPtr edges,
                                                 XyzCloud::ConstPtr planes) {
  auto t = std::make_shared<FeatureTarget>();
  t->edges = std::move(edges);
  t->planes = std::move(planes);
  if (!t->edges->empty()) t->edge_tree.setInputCloud(t->edges);
  if (!t->planes->empty()) t->plane_tree.setInputCloud(t->planes);
  return t;
}

RegistrationResult register_features(const XyzCloud& edges, const XyzCloud& planes,
                                     const FeatureTarget& target, const Eigen::Isometry3d& guess,
                                     const RegistrationOptions& o) {
  RegistrationResult res;
  Eigen::Quaterniond q(guess.rotation());
  double qv[4] = {q.x(), q.y(), q.z(), q.w()};
  double tv[3] = {guess.translation().x(), guess.translation().y(), guess.translation().z()};
  std::vector<Eigen::Vector3d> nn;
  for (int round = 0; round < o.rounds; ++round) {
    const Eigen::Isometry3d T =
        Eigen::Translation3d(tv[0], tv[1], tv[2]) * Eigen::Quaterniond(qv[3], qv[0], qv[1], qv[2]);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss, every block
    ceres::Problem problem(po);
    ceres::HuberLoss huber(o.huber);
    ceres::LossFunction* loss = &huber;
    problem.AddParameterBlock(qv, 4, new ceres::EigenQuaternionManifold);
    problem.AddParameterBlock(tv, 3);
    res.edge_matches = res.plane_matches = 0;
    for (const auto& pt : edges) {
      const Eigen::Vector3d p = vec(pt), x = T * p;
      if (!target.edges || !neighbours(target.edge_tree, *target.edges, x, o.max_distance, nn)) {
        continue;
      }
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& v : nn) c += v;
      c /= 5.0;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (const auto& v : nn) cov += (v - c) * (v - c).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
      if (es.eigenvalues()[2] <= 3.0 * es.eigenvalues()[1]) continue;  // not a line
      const Eigen::Vector3d u = es.eigenvectors().col(2);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EdgeResidual, 3, 4, 3>(
                                   new EdgeResidual{p, c + 0.1 * u, c - 0.1 * u}),
                               loss, qv, tv);
      ++res.edge_matches;
    }
    for (const auto& pt : planes) {
      const Eigen::Vector3d p = vec(pt), x = T * p;
      if (!target.planes || !neighbours(target.plane_tree, *target.planes, x, o.max_distance, nn)) {
        continue;
      }
      // n.x = -1 in least squares (A-LOAM), then normalised.
      Eigen::Matrix<double, 5, 3> A;
      for (int i = 0; i < 5; ++i) A.row(i) = nn[static_cast<std::size_t>(i)].transpose();
      Eigen::Vector3d n = A.colPivHouseholderQr().solve(-Eigen::Matrix<double, 5, 1>::Ones());
      const double inv = 1.0 / n.norm();
      if (!std::isfinite(inv)) continue;
      n *= inv;
      bool flat = true;
      for (const auto& v : nn) flat = flat && std::abs(n.dot(v) + inv) <= 0.2;
      if (!flat) continue;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PlaneResidual, 1, 4, 3>(new PlaneResidual{p, n, inv}),
          loss, qv, tv);
      ++res.plane_matches;
    }
    if (res.edge_matches + res.plane_matches < o.min_correspondences) {
      res.ok = false;
      res.T_target_source = guess;
      return res;
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = o.iterations;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    res.final_cost = summary.final_cost;
  }
  res.T_target_source =
      Eigen::Translation3d(tv[0], tv[1], tv[2]) * Eigen::Quaterniond(qv[3], qv[0], qv[1], qv[2]);
  res.ok = res.T_target_source.matrix().allFinite();
  if (!res.ok) res.T_target_source = guess;
  return res;
}

}  // namespace agrimap::lidar_odometry
