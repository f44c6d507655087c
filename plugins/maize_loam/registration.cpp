#include "registration.h"

#include <ceres/ceres.h>

#include <cmath>

namespace agrimap::maize {

namespace {

double nearest_line(const std::vector<Line>& ref, const Eigen::Vector3d& p, int* best) {
  double d_best = 1e9;
  *best = -1;
  for (std::size_t j = 0; j < ref.size(); ++j) {
    const Eigen::Vector2d dxy = (ref[j].point - p).head<2>();
    if (dxy.squaredNorm() > 1.0) continue;  // cheap reject: lines are near vertical
    const double d = ref[j].distance(p);
    if (d < d_best) {
      d_best = d;
      *best = static_cast<int>(j);
    }
  }
  return d_best;
}

// |v x (R p + t - p_m)|: formula 7's point-to-line distance, as a 3-vector.
struct PointToLine {
  Eigen::Vector3d p, pm, v;
  template <class T>
  bool operator()(const T* q, const T* t, T* r) const {
    Eigen::Map<const Eigen::Quaternion<T>> Q(q);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> Tt(t);
    const Eigen::Matrix<T, 3, 1> x = Q * p.cast<T>() + Tt - pm.cast<T>();
    const Eigen::Matrix<T, 3, 1> c = v.cast<T>().cross(x);
    r[0] = c[0];
    r[1] = c[1];
    r[2] = c[2];
    return true;
  }
};

// w (n . (R p + t) + d): a ground point to the reference plane under it.
struct PointToPlane {
  Eigen::Vector3d p, n;
  double d, w;
  template <class T>
  bool operator()(const T* q, const T* t, T* r) const {
    Eigen::Map<const Eigen::Quaternion<T>> Q(q);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> Tt(t);
    r[0] = T(w) * (n.cast<T>().dot(Q * p.cast<T>() + Tt) + T(d));
    return true;
  }
};

// w * (roll, pitch) of the rotation from the prior, in the prior's frame (small angles).
struct TiltPrior {
  Eigen::Quaterniond prior_inv;
  double w;
  template <class T>
  bool operator()(const T* q, const T*, T* r) const {
    Eigen::Map<const Eigen::Quaternion<T>> Q(q);
    const Eigen::Quaternion<T> d = prior_inv.cast<T>() * Q;
    const T s = d.w() < T(0) ? T(-2) : T(2);
    r[0] = T(w) * s * d.x();
    r[1] = T(w) * s * d.y();
    return true;
  }
};

}  // namespace

std::vector<int> associate(const std::vector<StalkFeature>& cur, const Eigen::Isometry3d& T_ref_cur,
                           const std::vector<Line>& ref, const AssociationOptions& o) {
  std::vector<int> match(cur.size(), -1);
  std::vector<int> votes(ref.size());
  for (std::size_t i = 0; i < cur.size(); ++i) {
    std::fill(votes.begin(), votes.end(), 0);
    for (const auto& p : cur[i].points) {
      int j = -1;
      if (nearest_line(ref, T_ref_cur * p, &j) < o.gate && j >= 0)
        ++votes[static_cast<std::size_t>(j)];
    }
    const auto it = std::max_element(votes.begin(), votes.end());
    if (it != votes.end() && *it > 0 &&
        *it >= o.min_vote_share * static_cast<double>(cur[i].points.size())) {
      match[i] = static_cast<int>(it - votes.begin());
    }
  }
  return match;
}

RegistrationResult register_stalks(const std::vector<StalkFeature>& cur,
                                   const std::vector<int>& match, const std::vector<Line>& ref,
                                   const std::vector<Eigen::Vector3d>& ground_points,
                                   const RefGround& ref_ground, const Eigen::Isometry3d& prior,
                                   const RegistrationOptions& o) {
  RegistrationResult res;
  res.T_ref_cur = prior;
  for (int m : match) res.matches += m >= 0;
  if (res.matches < o.min_matches) {
    res.used_prior = true;
    res.prior_reason = PriorReason::kFewMatches;
    res.warnings.push_back(std::to_string(res.matches) + " stalks matched (fewer than " +
                           std::to_string(o.min_matches) + "): the motion prior is kept");
    return res;
  }
  Eigen::Quaterniond q(prior.rotation());
  Eigen::Vector3d t = prior.translation();
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddParameterBlock(q.coeffs().data(), 4, new ceres::EigenQuaternionManifold);
  problem.AddParameterBlock(t.data(), 3);
  for (std::size_t i = 0; i < cur.size(); ++i) {
    if (match[i] < 0) continue;
    const Line& l = ref[static_cast<std::size_t>(match[i])];
    for (const auto& p : cur[i].points) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PointToLine, 3, 4, 3>(new PointToLine{p, l.point, l.dir}),
          new ceres::HuberLoss(o.huber), q.coeffs().data(), t.data());
    }
  }
  if (ref_ground.ground && !ground_points.empty() && o.ground_weight > 0) {
    const Eigen::Isometry3d T_sweep_ref = ref_ground.T_ref_sweep.inverse();
    // Evenly over range (1 m bins), not over points: most ground returns lie within 3 m, and
    // those alone leave the pitch about a point 2 m ahead free.
    std::vector<std::vector<std::size_t>> bins(12);
    for (std::size_t k = 0; k < ground_points.size(); ++k) {
      const auto b = static_cast<std::size_t>(ground_points[k].head<2>().norm());
      bins[std::min(b, bins.size() - 1)].push_back(k);
    }
    std::vector<std::size_t> picked;
    const std::size_t quota =
        static_cast<std::size_t>(std::max(1, o.ground_samples)) / bins.size() + 1;
    for (const auto& bin : bins) {
      const std::size_t step = std::max<std::size_t>(1, bin.size() / quota);
      for (std::size_t j = 0; j < bin.size(); j += step) picked.push_back(bin[j]);
    }
    for (const std::size_t k : picked) {
      const Eigen::Vector3d in_sweep = T_sweep_ref * (prior * ground_points[k]);
      const Plane& pl = ref_ground.ground->plane_at(std::hypot(in_sweep.x(), in_sweep.y()));
      // The plane in the reference frame.
      const Eigen::Vector3d n = ref_ground.T_ref_sweep.rotation() * pl.n;
      const double d = pl.d - n.dot(ref_ground.T_ref_sweep.translation());
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointToPlane, 1, 4, 3>(
                                   new PointToPlane{ground_points[k], n, d, o.ground_weight}),
                               new ceres::HuberLoss(o.huber), q.coeffs().data(), t.data());
    }
  }
  if (o.tilt_weight > 0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TiltPrior, 2, 4, 3>(new TiltPrior{
                                 Eigen::Quaterniond(prior.rotation()).inverse(), o.tilt_weight}),
                             nullptr, q.coeffs().data(), t.data());
  }
  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  res.iterations = static_cast<int>(summary.iterations.size());
  res.cost = summary.final_cost;
  res.converged = summary.termination_type == ceres::CONVERGENCE;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  const Eigen::Isometry3d delta = prior.inverse() * T;
  const double rot = Eigen::AngleAxisd(delta.rotation()).angle();
  if (delta.translation().norm() > o.max_correction || rot > o.max_rotation) {
    res.used_prior = true;
    res.prior_reason = PriorReason::kJump;
    res.warnings.push_back("the stalk match moved the pose " +
                           std::to_string(delta.translation().norm()) + " m / " +
                           std::to_string(rot * 180.0 / M_PI) +
                           " deg from the prior (over the limit): the prior is kept");
    return res;
  }
  res.T_ref_cur = T;
  return res;
}

}  // namespace agrimap::maize
