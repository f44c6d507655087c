#include "eval/trajectory.h"

#include <cmath>
#include <sstream>

namespace agrimap::eval {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

void append(std::vector<std::string>* to, const std::vector<std::string>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

}  // namespace

double rotation_angle(const Eigen::Matrix3d& R) {
  // Through the quaternion: 2 atan2(|v|, |w|) stays accurate near 0 and near pi.
  return Eigen::AngleAxisd(Eigen::Quaterniond(R).normalized()).angle();
}

Eigen::Isometry3d relative_pose_error(const Eigen::Isometry3d& Q_i, const Eigen::Isometry3d& Q_j,
                                      const Eigen::Isometry3d& P_i, const Eigen::Isometry3d& P_j) {
  return (Q_i.inverse() * Q_j).inverse() * (P_i.inverse() * P_j);
}

Expected<AlignedTrajectories> associate_and_align(const Trajectory& ref, const Trajectory& est,
                                                  const AssociationOptions& association,
                                                  Alignment alignment) {
  auto assoc = associate_trajectories(ref, est, association);
  if (!assoc) return Error{assoc.error()};
  auto align = estimate_alignment(assoc->ref, assoc->est, alignment);
  if (!align) return Error{align.error()};
  AlignedTrajectories out;
  out.est = apply_alignment(assoc->est, *align);
  out.ref = std::move(assoc->ref);
  out.association = std::move(assoc->association);
  out.alignment = std::move(*align);
  append(&out.warnings, out.association.warnings);
  append(&out.warnings, out.alignment.warnings);
  return out;
}

Expected<ApeResult> compute_ape(const Trajectory& ref, const Trajectory& est,
                                const ApeOptions& options) {
  auto aligned = associate_and_align(ref, est, options.association, options.alignment);
  if (!aligned) return Error{aligned.error()};
  ApeResult r;
  const std::size_t n = aligned->ref.size();
  r.associated = n;
  r.stamps.reserve(n);
  r.translation_errors.reserve(n);
  r.rotation_errors.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Isometry3d& Q = aligned->ref.poses[k].T_world_body;
    const Eigen::Isometry3d& P = aligned->est.poses[k].T_world_body;
    r.stamps.push_back(aligned->ref.poses[k].stamp);
    r.translation_errors.push_back((P.translation() - Q.translation()).norm());
    r.rotation_errors.push_back(rotation_angle(Q.linear().transpose() * P.linear()) * kRadToDeg);
  }
  r.translation = compute_statistics(r.translation_errors);
  r.rotation = compute_statistics(r.rotation_errors);
  r.alignment = aligned->alignment;
  r.warnings = aligned->warnings;
  return r;
}

const char* to_string(DeltaUnit unit) { return unit == DeltaUnit::kFrames ? "frames" : "m"; }

Expected<DeltaUnit> parse_delta_unit(const std::string& text) {
  if (text == "frames" || text == "f") return DeltaUnit::kFrames;
  if (text == "m" || text == "metres" || text == "meters") return DeltaUnit::kMetres;
  return Error{"unknown delta unit '" + text + "' (expected frames or m)"};
}

Expected<RpeResult> compute_rpe(const Trajectory& ref, const Trajectory& est,
                                const RpeOptions& options) {
  const bool frames = options.delta_unit == DeltaUnit::kFrames;
  if (frames && !(options.delta >= 1.0 && std::floor(options.delta) == options.delta)) {
    return Error{"RPE delta in frames must be a whole number >= 1"};
  }
  if (!frames && !(options.delta > 0.0 && std::isfinite(options.delta))) {
    return Error{"RPE delta in metres must be > 0"};
  }
  if (!(options.rel_tolerance >= 0.0)) return Error{"RPE rel_tolerance must be >= 0"};
  auto aligned = associate_and_align(ref, est, options.association, options.alignment);
  if (!aligned) return Error{aligned.error()};
  const Trajectory& Q = aligned->ref;
  const Trajectory& P = aligned->est;

  RpeResult r;
  r.associated = Q.size();
  r.alignment = aligned->alignment;
  r.warnings = aligned->warnings;
  r.pairs =
      frames ? pairs_by_frames(Q.size(), static_cast<std::size_t>(options.delta), options.all_pairs)
             : pairs_by_path(options.pairs_from_reference ? Q : P, options.delta,
                             options.delta * options.rel_tolerance, options.all_pairs);
  if (r.pairs.empty()) {
    std::ostringstream s;
    s << "RPE found no pose pair " << options.delta << ' ' << to_string(options.delta_unit)
      << " apart among " << Q.size() << " associated poses";
    if (!frames)
      s << " (path length " << (options.pairs_from_reference ? Q : P).path_length() << " m)";
    return Error{s.str()};
  }
  for (const auto& [i, j] : r.pairs) {
    const Eigen::Isometry3d E =
        relative_pose_error(Q.poses[i].T_world_body, Q.poses[j].T_world_body,
                            P.poses[i].T_world_body, P.poses[j].T_world_body);
    r.stamps.push_back(Q.poses[j].stamp);
    r.translation_errors.push_back(E.translation().norm());
    r.rotation_errors.push_back(rotation_angle(E.linear()) * kRadToDeg);
  }
  r.translation = compute_statistics(r.translation_errors);
  r.rotation = compute_statistics(r.rotation_errors);
  if (r.pairs.size() == 1) r.warnings.push_back("only 1 pose pair compared");
  return r;
}

Expected<RpeAverageResult> compute_rpe_average(const Trajectory& ref, const Trajectory& est,
                                               const ApeOptions& options) {
  auto aligned = associate_and_align(ref, est, options.association, options.alignment);
  if (!aligned) return Error{aligned.error()};
  const Trajectory& Q = aligned->ref;
  const Trajectory& P = aligned->est;
  const std::size_t n = Q.size();
  if (n < 2)
    return Error{"RPE average needs at least 2 associated poses, got " + std::to_string(n)};
  RpeAverageResult r;
  r.associated = n;
  r.warnings = aligned->warnings;
  double sum = 0.0;
  for (std::size_t dt = 1; dt < n; ++dt) {
    double sum_sq = 0.0;
    for (std::size_t i = 0; i + dt < n; ++i) {
      const Eigen::Isometry3d E =
          relative_pose_error(Q.poses[i].T_world_body, Q.poses[i + dt].T_world_body,
                              P.poses[i].T_world_body, P.poses[i + dt].T_world_body);
      sum_sq += E.translation().squaredNorm();
    }
    const double rmse = std::sqrt(sum_sq / static_cast<double>(n - dt));  // formula 8, m = n - dt
    r.rmse_per_delta.push_back(rmse);
    sum += rmse;
  }
  r.rmse = sum / static_cast<double>(n - 1);
  return r;
}

}  // namespace agrimap::eval
