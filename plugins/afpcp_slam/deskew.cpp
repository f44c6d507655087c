#include "deskew.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace agrimap::afpcp {

OdometryTrack::OdometryTrack(std::vector<Odometry> messages) {
  std::stable_sort(messages.begin(), messages.end(),
                   [](const Odometry& a, const Odometry& b) { return a.stamp < b.stamp; });
  for (const auto& m : messages) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = m.orientation.normalized().toRotationMatrix();
    T.translation() = m.position;
    stamps_.push_back(m.stamp);
    samples_.push_back(to_pose2(T));
  }
}

bool OdometryTrack::covers(double t0, double t1) const {
  constexpr double kSlack = 1e-6;  // [s] stamps come from integer nanoseconds
  return !stamps_.empty() && stamps_.front() <= t0 + kSlack && stamps_.back() >= t1 - kSlack;
}

std::optional<Pose2> OdometryTrack::at(double stamp) const {
  if (samples_.empty()) return std::nullopt;
  if (samples_.size() == 1) return samples_.front();
  auto it = std::lower_bound(stamps_.begin(), stamps_.end(), stamp);
  std::size_t hi = static_cast<std::size_t>(it - stamps_.begin());
  hi = std::clamp<std::size_t>(hi, 1, samples_.size() - 1);
  const std::size_t lo = hi - 1;
  const double dt = stamps_[hi] - stamps_[lo];
  const double a = dt > 0 ? (stamp - stamps_[lo]) / dt : 0.0;
  const Pose2& p = samples_[lo];
  const Pose2& q = samples_[hi];
  return Pose2{p.x + a * (q.x - p.x), p.y + a * (q.y - p.y),
               wrap_angle(p.yaw + a * angle_difference(q.yaw, p.yaw))};
}

DeskewResult deskew_cloud(const Cloud& cloud_base, double sweep_start, double scan_time,
                          const OdometryTrack& odometry) {
  DeskewResult out;
  out.cloud = cloud_base;
  float t_max = 0.0f;
  for (const auto& p : cloud_base.points) t_max = std::max(t_max, p.time);
  const double t_end = sweep_start + std::max<double>(scan_time, t_max);
  out.covered = odometry.covers(sweep_start, t_end);
  if (odometry.size() < 2) {
    out.warning = "no odometry around the sweep at " + std::to_string(sweep_start) +
                  " s: points left as measured";
    return out;
  }
  if (!out.covered) {
    out.warning = "odometry does not cover the sweep [" + std::to_string(sweep_start) + ", " +
                  std::to_string(t_end) + "] s: poses extrapolated";
  }
  const Pose2 p0 = *odometry.at(sweep_start);
  const Eigen::Matrix2d R0_inv = Eigen::Rotation2Dd(-p0.yaw).toRotationMatrix();
  const Eigen::Vector2d R0_inv_l0 = R0_inv * Eigen::Vector2d(p0.x, p0.y);
  // The pose at a point's time, reused while the time repeats (the rings of one firing share
  // it): the same values as evaluating it per point, without the search and sin/cos.
  float last_time = std::numeric_limits<float>::quiet_NaN();
  Eigen::Matrix2d Ri = Eigen::Matrix2d::Identity();
  Eigen::Vector2d li = Eigen::Vector2d::Zero();
  for (auto& pt : out.cloud.points) {
    if (!(pt.time == last_time)) {
      const Pose2 pi = *odometry.at(sweep_start + pt.time);
      Ri = Eigen::Rotation2Dd(pi.yaw).toRotationMatrix();
      li = Eigen::Vector2d(pi.x, pi.y);
      last_time = pt.time;
    }
    const Eigen::Vector2d p(pt.x, pt.y);
    const Eigen::Vector2d o = Ri * p + li;             // 5
    const Eigen::Vector2d q = R0_inv * o - R0_inv_l0;  // 6b
    out.max_shift = std::max(out.max_shift, (q - p).norm());
    pt.x = static_cast<float>(q.x());
    pt.y = static_cast<float>(q.y());
  }
  out.applied = true;
  return out;
}

}  // namespace agrimap::afpcp
