// Planar rigid transforms on agrimap::Pose2 (x, y [m], yaw [rad]): composition, inverse and
// point mapping, as T_a_c = T_a_b * T_b_c.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "model/trajectory.h"

namespace agrimap::afpcp {

// One degree [rad].
inline constexpr double kDegree = M_PI / 180.0;

// compose() and inverse() are model/trajectory.h's.
using agrimap::compose;
using agrimap::inverse;

// p_a = T_a_b * p_b [m].
inline Eigen::Vector2d transform(const Pose2& a_b, const Eigen::Vector2d& p_b) {
  const double c = std::cos(a_b.yaw), s = std::sin(a_b.yaw);
  return {a_b.x + c * p_b.x() - s * p_b.y(), a_b.y + s * p_b.x() + c * p_b.y()};
}
// Translation distance [m] between two poses.
inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace agrimap::afpcp
