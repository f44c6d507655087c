#include "edit/lane_snap.h"

#include <algorithm>
#include <cmath>

namespace agrimap::edit {

std::optional<Eigen::Vector2d> snap_to_ridge(const OccupancyGrid& map, const Eigen::Vector2d& p,
                                             double radius, double max_clearance) {
  const GridGeometry& g = map.geometry;
  if (g.resolution <= 0.0 || map.data.size() != g.cell_count() || !p.allFinite()) {
    return std::nullopt;
  }
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  const int c = static_cast<int>(std::ceil(max_clearance / g.resolution));
  const Eigen::Vector2i at = g.world_to_cell(p);
  auto free = [&](int x, int y) { return g.contains(x, y) && map.at(x, y) == 0; };
  // Clearance [cells] of a free cell: the distance to the nearest cell that is not free,
  // searched in growing squares (a cell outside the grid is not free), capped at c.
  auto clearance = [&](int x, int y) {
    double best = c;
    for (int k = 1; k <= c && k < best + 1; ++k) {
      for (int dy = -k; dy <= k; ++dy) {
        for (int dx = -k; dx <= k; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != k || free(x + dx, y + dy)) continue;
          best = std::min(best, std::hypot(dx, dy));
        }
      }
    }
    return best;
  };
  std::optional<Eigen::Vector2d> out;
  double best_clear = -1.0, best_dist = 0.0;
  for (int y = at.y() - r; y <= at.y() + r; ++y) {
    for (int x = at.x() - r; x <= at.x() + r; ++x) {
      if (!free(x, y)) continue;
      const Eigen::Vector2d centre = g.cell_centre(x, y);
      const double d = (centre - p).norm();
      if (d > radius) continue;
      const double cl = clearance(x, y);
      if (cl > best_clear || (cl == best_clear && d < best_dist)) {
        best_clear = cl, best_dist = d, out = centre;
      }
    }
  }
  return out;
}

}  // namespace agrimap::edit
