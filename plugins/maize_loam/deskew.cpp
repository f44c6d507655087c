#include "deskew.h"

#include <algorithm>
#include <cmath>

namespace agrimap::maize {

std::optional<double> deskew_sweep(Cloud* level, const Eigen::Isometry3d& delta, double dt) {
  if (!(dt > 0)) return std::nullopt;
  for (const auto& p : *level) {
    if (!(p.time >= -dt && p.time <= 2 * dt)) return std::nullopt;
  }
  const Eigen::Quaterniond q(delta.rotation());
  const Eigen::Vector3d t = delta.translation();
  double moved = 0.0;
  for (auto& p : *level) {
    const double s = p.time / dt;
    const Eigen::Isometry3d T =
        Eigen::Translation3d(s * t) * Eigen::Quaterniond::Identity().slerp(s, q);
    const Eigen::Vector3d before(p.x, p.y, p.z);
    const Eigen::Vector3d after = T * before;
    moved = std::max(moved, (after - before).norm());
    p.x = static_cast<float>(after.x());
    p.y = static_cast<float>(after.y());
    p.z = static_cast<float>(after.z());
  }
  return moved;
}

}  // namespace agrimap::maize
