#include "free_space.h"

#include <cmath>

#include "geometry2d.h"

namespace agrimap::afpcp {

double beam_conflict_share(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& returns,
                           const Pose2& pose, double margin) {
  if (returns.empty() || grid.empty()) return 0.0;
  const Eigen::Vector2d start(pose.x, pose.y);
  const double step = grid.resolution() / 3.0;  // as ProbabilityGrid::insert samples free space
  std::size_t crossing = 0;
  for (const auto& p : returns) {
    const Eigen::Vector2d end = transform(pose, p);
    const double len = (end - start).norm();
    const Eigen::Vector2d dir = (end - start) / std::max(len, 1e-9);
    for (double t = 0.0; t < len - margin; t += step) {
      const Eigen::Vector2i c = grid.cell(start + t * dir);
      if (grid.raw(c.x(), c.y()) > 0.5f) {
        ++crossing;
        break;
      }
    }
  }
  return static_cast<double>(crossing) / static_cast<double>(returns.size());
}

}  // namespace agrimap::afpcp
