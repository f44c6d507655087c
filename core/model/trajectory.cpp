#include "model/trajectory.h"

#include "model/atomic_file.h"
#include "model/text_fields.h"

#include <unistd.h>

#include <Eigen/SVD>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace agrimap {
namespace {

constexpr double kPi = 3.14159265358979323846;

Expected<std::string> read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open '" + path + "' for reading"};
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return Error{"read error in '" + path + "'"};
  return s.str();
}

}  // namespace

Pose3 Pose3::from(double stamp, const Eigen::Vector3d& position,
                  const Eigen::Quaterniond& orientation) {
  Pose3 p;
  p.stamp = stamp;
  p.T_world_body.linear() = orientation.normalized().toRotationMatrix();
  p.T_world_body.translation() = position;
  return p;
}

double Trajectory::path_length() const {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    length += (poses[i].position() - poses[i - 1].position()).norm();
  }
  return length;
}

bool Trajectory::is_sorted() const {
  for (std::size_t i = 1; i < poses.size(); ++i) {
    if (poses[i].stamp < poses[i - 1].stamp) return false;
  }
  return true;
}

std::size_t product_bytes(const Trajectory& trajectory) {
  return sizeof(trajectory) + trajectory.poses.capacity() * sizeof(Pose3) +
         trajectory.frame_id.capacity() + trajectory.child_frame_id.capacity();
}

double wrap_angle(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double angle_difference(double to, double from) { return wrap_angle(to - from); }

Pose2 to_pose2(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  return {T.translation().x(), T.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Isometry3d to_isometry(const Pose2& pose, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x, pose.y, z);
  return T;
}

Expected<Trajectory> parse_tum(const std::string& text, const std::string& source_name) {
  Trajectory traj;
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
      return Error{where + "expected 8 numbers (timestamp tx ty tz qx qy qz qw), got " +
                   std::to_string(v.size())};
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen order: w x y z
    if (q.norm() < 1e-9) return Error{where + "quaternion has zero length"};
    traj.poses.push_back(Pose3::from(v[0], Eigen::Vector3d(v[1], v[2], v[3]), q));
  }
  return traj;
}

Expected<Trajectory> read_tum(const std::string& path) {
  auto text = read_text(path);
  if (!text) return Error{text.error()};
  return parse_tum(*text, path);
}

std::string format_tum(const Trajectory& trajectory) {
  std::string s = "# timestamp tx ty tz qx qy qz qw\n";
  for (const Pose3& p : trajectory.poses) {
    const Eigen::Vector3d t = p.position();
    const Eigen::Quaterniond q = p.orientation().normalized();
    const double values[8] = {p.stamp, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
    for (int i = 0; i < 8; ++i) {
      if (i) s += ' ';
      s += format_number(values[i]);
    }
    s += '\n';
  }
  return s;
}

Status write_tum(const Trajectory& trajectory, const std::string& path) {
  return write_file_atomically(path, format_tum(trajectory));
}

Expected<Trajectory> parse_kitti(const std::string& text, const std::string& source_name) {
  Trajectory traj;
  std::istringstream in(text);
  std::string line, bad;
  std::vector<double> v;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string where = source_name + ":" + std::to_string(line_no) + ": ";
    if (!parse_number_fields(line, &v, &bad, /*comments=*/false)) {
      return Error{where + "'" + bad + "' is not a finite number"};
    }
    if (v.empty()) continue;
    if (v.size() != 12) {
      return Error{where + "expected 12 numbers (3x4 pose matrix, row-major), got " +
                   std::to_string(v.size())};
    }
    Eigen::Matrix3d R;
    R << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
    if (R.determinant() < 1e-6) return Error{where + "3x3 part is not a rotation matrix"};
    // Nearest rotation (polar decomposition): KITTI files carry rounding in R.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Quaterniond q(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose()));
    const double stamp = static_cast<double>(traj.poses.size());
    traj.poses.push_back(Pose3::from(stamp, Eigen::Vector3d(v[3], v[7], v[11]), q));
  }
  return traj;
}

Expected<Trajectory> read_kitti(const std::string& path) {
  auto text = read_text(path);
  if (!text) return Error{text.error()};
  return parse_kitti(*text, path);
}

std::string format_kitti(const Trajectory& trajectory) {
  std::string s;
  for (const Pose3& p : trajectory.poses) {
    const Eigen::Matrix<double, 3, 4> M = p.T_world_body.matrix().topRows<3>();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (r || c) s += ' ';
        s += format_number(M(r, c));
      }
    }
    s += '\n';
  }
  return s;
}

Status write_kitti(const Trajectory& trajectory, const std::string& path) {
  return write_file_atomically(path, format_kitti(trajectory));
}

}  // namespace agrimap
