#include "eval/alignment.h"

#include <Eigen/SVD>
#include <algorithm>

namespace agrimap::eval {
namespace {

Eigen::Matrix3Xd positions(const Trajectory& t) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    m.col(static_cast<Eigen::Index>(i)) = t.poses[i].position();
  }
  return m;
}

// Singular values of the centred point set, largest first: spread along the principal axes.
Eigen::VectorXd spread(const Eigen::MatrixXd& points) {
  const Eigen::MatrixXd centred = points.colwise() - points.rowwise().mean();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
}

}  // namespace

const char* to_string(Alignment alignment) {
  switch (alignment) {
    case Alignment::kNone:
      return "none";
    case Alignment::kOrigin:
      return "origin";
    case Alignment::kSE2:
      return "se2";
    case Alignment::kSE3:
      return "se3";
    case Alignment::kSim3:
      return "sim3";
  }
  return "none";
}

Expected<Alignment> parse_alignment(const std::string& text) {
  for (Alignment a :
       {Alignment::kNone, Alignment::kOrigin, Alignment::kSE2, Alignment::kSE3, Alignment::kSim3}) {
    if (text == to_string(a)) return a;
  }
  return Error{"unknown alignment '" + text + "' (expected none, origin, se2, se3 or sim3)"};
}

Expected<AlignmentResult> estimate_alignment(const Trajectory& ref, const Trajectory& est,
                                             Alignment alignment) {
  if (ref.size() != est.size()) {
    return Error{"alignment needs associated trajectories of equal length, got " +
                 std::to_string(ref.size()) + " and " + std::to_string(est.size())};
  }
  AlignmentResult r;
  if (alignment == Alignment::kNone) return r;
  const std::size_t needed = alignment == Alignment::kOrigin ? 1
                             : alignment == Alignment::kSE2  ? 2
                                                             : 3;
  if (est.size() < needed) {
    return Error{std::string(to_string(alignment)) + " alignment needs at least " +
                 std::to_string(needed) + " associated poses, got " + std::to_string(est.size())};
  }
  if (alignment == Alignment::kOrigin) {
    r.T_ref_est = ref.poses.front().T_world_body * est.poses.front().T_world_body.inverse();
    return r;
  }

  const Eigen::Matrix3Xd src = positions(est), dst = positions(ref);
  if (alignment == Alignment::kSE2) {
    // Dynamic-size matrices: GCC 12 reports a false -Wstringop-overread inside Eigen's
    // fixed-size 2D Umeyama.
    const Eigen::MatrixXd src2 = src.topRows<2>(), dst2 = dst.topRows<2>();
    if (spread(src2)(0) < 1e-12) {
      return Error{"se2 alignment is undetermined: all estimate positions coincide in x-y"};
    }
    const Eigen::MatrixXd T2 = Eigen::umeyama(src2, dst2, false);
    r.T_ref_est.linear().topLeftCorner<2, 2>() = T2.topLeftCorner<2, 2>();
    r.T_ref_est.translation().head<2>() = T2.topRightCorner<2, 1>();
    return r;
  }

  const Eigen::VectorXd s = spread(src);
  if (s(0) < 1e-12) {
    return Error{std::string(to_string(alignment)) +
                 " alignment is undetermined: all estimate positions coincide"};
  }
  if (s(1) < 1e-9 * s(0)) {
    r.warnings.push_back(
        "estimate positions are collinear: the rotation about their line is "
        "not determined by the alignment");
  }
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, alignment == Alignment::kSim3);
  r.scale = alignment == Alignment::kSim3 ? T.topLeftCorner<3, 3>().col(0).norm() : 1.0;
  r.T_ref_est.linear() = T.topLeftCorner<3, 3>() / r.scale;
  r.T_ref_est.translation() = T.topRightCorner<3, 1>();
  return r;
}

Trajectory apply_alignment(const Trajectory& est, const AlignmentResult& alignment) {
  Trajectory out = est;
  const Eigen::Matrix3d R = alignment.T_ref_est.linear();
  const Eigen::Vector3d t = alignment.T_ref_est.translation();
  for (Pose3& p : out.poses) {
    const Eigen::Vector3d position = alignment.scale * (R * p.position()) + t;
    p.T_world_body.linear() = R * p.T_world_body.linear();
    p.T_world_body.translation() = position;
  }
  return out;
}

}  // namespace agrimap::eval
