// Planar rigid transforms on agrimap::Pose2 (x, y [m], yaw [rad]): composition, inverse and
// point mapping, as T_a_c = T_a_b * T_b_c.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "model/trajectory.h"

namespace agrimap::afpcp {

// One degree [rad].
inline constexpr double kDegree = M_PI / 180.0;

// T_a_c = T_a_b * T_b_c.
inline Pose2 compose(const Pose2& a_b, const Pose2& b_c) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {a_b.x + c * b_c.x - s * b_c.y, a_b.y + s * b_c.x + c * b_c.y,
          wrap_angle(a_b.yaw + b_c.yaw)};
}
// T_b_a from T_a_b.
inline Pose2 inverse(const Pose2& a_b) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {-c * a_b.x - s * a_b.y, s * a_b.x - c * a_b.y, wrap_angle(-a_b.yaw)};
}
// p_a = T_a_b * p_b [m].
inline Eigen::Vector2d transform(const Pose2& a_b, const Eigen::Vector2d& p_b) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {a_b.x + c * p_b.x() - s * p_b.y(), a_b.y + s * p_b.x() + c * p_b.y()};
}
// Translation distance [m] between two poses.
inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace agrimap::afpcp
