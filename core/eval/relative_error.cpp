#include "eval/relative_error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "eval/trajectory.h"
#include "model/text_fields.h"

namespace agrimap::eval {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Inverse of rotation_from_rpy (roll, pitch, yaw) [rad], pitch in [-pi/2, pi/2].
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

}  // namespace

Expected<RelativeTrajectoryError> compute_relative_trajectory_error(
    const Trajectory& ref, const Trajectory& est, const RelativeTrajectoryErrorOptions& options) {
  auto aligned = associate_and_align(ref, est, options.association, options.alignment);
  if (!aligned) return Error{aligned.error()};
  const Association& a = aligned->association;
  RelativeTrajectoryError r;
  r.associated = a.size();
  r.warnings = aligned->warnings;
  // Path along the full reference between the first and last associated poses, so a sparse
  // estimate does not shorten the path to chords.
  for (std::size_t i = a.ref_indices.front() + 1; i <= a.ref_indices.back(); ++i) {
    r.path_length += (ref.poses[i].position() - ref.poses[i - 1].position()).norm();
  }
  if (!(r.path_length > 0.0)) {
    return Error{"relative trajectory error is undefined: the reference path has zero length"};
  }
  r.goal_distance =
      (aligned->est.poses.back().position() - aligned->ref.poses.back().position()).norm();
  r.percent = 100.0 * r.goal_distance / r.path_length;
  return r;
}

Expected<std::vector<Relation>> parse_relations(const std::string& text,
                                                const std::string& source_name) {
  std::vector<Relation> relations;
  std::istringstream in(text);
  std::string line, bad;
  std::vector<double> v;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string where = source_name + ":" + std::to_string(line_no) + ": ";
    if (!parse_number_fields(line, &v, &bad)) {
      return Error{where + "'" + bad + "' is not a finite number"};
    }
    if (v.empty()) continue;
    if (v.size() != 8) {
      return Error{where + "expected 8 numbers (t1 t2 x y z roll pitch yaw), got " +
                   std::to_string(v.size())};
    }
    Relation rel;
    rel.t1 = v[0];
    rel.t2 = v[1];
    rel.T_1_2.linear() = rotation_from_rpy(v[5], v[6], v[7]);
    rel.T_1_2.translation() = Eigen::Vector3d(v[2], v[3], v[4]);
    relations.push_back(rel);
  }
  return relations;
}

Expected<std::vector<Relation>> read_relations(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open '" + path + "' for reading"};
  std::ostringstream s;
  s << in.rdbuf();
  return parse_relations(s.str(), path);
}

std::string format_relations(const std::vector<Relation>& relations) {
  std::string s = "# t1 t2 x y z roll pitch yaw\n";
  for (const Relation& rel : relations) {
    const Eigen::Vector3d t = rel.T_1_2.translation();
    const Eigen::Vector3d rpy = rpy_from_rotation(rel.T_1_2.linear());
    for (double value : {rel.t1, rel.t2, t.x(), t.y(), t.z(), rpy.x(), rpy.y(), rpy.z()}) {
      if (s.back() != '\n') s += ' ';
      s += format_number(value);
    }
    s += '\n';
  }
  return s;
}

std::vector<Relation> sample_relations(const Trajectory& ref, double spacing) {
  std::vector<Relation> relations;
  if (ref.empty() || !(spacing > 0.0)) return relations;
  std::size_t from = 0;
  double path = 0.0;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    path += (ref.poses[i].position() - ref.poses[i - 1].position()).norm();
    if (path < spacing) continue;
    Relation rel;
    rel.t1 = ref.poses[from].stamp;
    rel.t2 = ref.poses[i].stamp;
    rel.T_1_2 = ref.poses[from].T_world_body.inverse() * ref.poses[i].T_world_body;
    relations.push_back(rel);
    from = i;
    path = 0.0;
  }
  return relations;
}

Expected<RelationErrorResult> compute_relation_error(const Trajectory& est,
                                                     const std::vector<Relation>& relations,
                                                     const RelationErrorOptions& options) {
  if (est.empty()) return Error{"estimated trajectory is empty"};
  if (relations.empty()) return Error{"no relations to evaluate"};
  if (!(options.max_diff >= 0.0)) return Error{"relation max_diff must be >= 0 s"};
  const StampIndex index(est);
  RelationErrorResult r;
  std::vector<double> trans, rot;
  for (const Relation& rel : relations) {
    const auto i = index.nearest(rel.t1, options.max_diff);
    const auto j = index.nearest(rel.t2, options.max_diff);
    if (!i || !j) {
      ++r.skipped;
      continue;
    }
    // delta_ij (-) delta*_ij = (delta*_ij)^-1 delta_ij with delta_ij = x_i^-1 x_j.
    const Eigen::Isometry3d delta =
        est.poses[*i].T_world_body.inverse() * est.poses[*j].T_world_body;
    const Eigen::Isometry3d E = rel.T_1_2.inverse() * delta;
    trans.push_back(E.translation().norm());
    rot.push_back(rotation_angle(E.linear()) * kRadToDeg);
  }
  r.used = trans.size();
  if (r.used == 0) {
    return Error{"none of the " + std::to_string(relations.size()) +
                 " relations has both stamps within " + format_number(options.max_diff) +
                 " s of an estimate pose"};
  }
  if (r.skipped > 0) {
    r.warnings.push_back(std::to_string(r.skipped) + " of " + std::to_string(relations.size()) +
                         " relations skipped: no estimate pose near a stamp");
  }
  if (r.used == 1) r.warnings.push_back("only 1 relation evaluated");
  r.translation = compute_statistics(trans);
  r.rotation = compute_statistics(rot);
  return r;
}

}  // namespace agrimap::eval
