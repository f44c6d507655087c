#include "correlative_matcher.h"

#include <algorithm>
#include <cmath>

#include "geometry2d.h"
#include "score_field.h"

namespace agrimap::afpcp {

double angular_search_step(double resolution, const std::vector<Eigen::Vector2d>& points) {
  double d = resolution;
  for (const auto& p : points) d = std::max(d, p.norm());
  return std::acos(std::clamp(1.0 - resolution * resolution / (2.0 * d * d), -1.0, 1.0));
}

double match_score(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                   const Pose2& pose) {
  return mean_cell_score(grid, points, pose, [&](int x, int y) { return grid.probability(x, y); });
}

namespace {

// Every candidate's sum is accumulated point by point (the points in their order, so the sums
// are those of a loop over the points per candidate), reading each point's (2n+1)^2 block of
// cells at once: the block stays in cache, the whole scan per candidate did not.
template <typename Grid, typename At>
MatchResult search(const Grid& grid, const std::vector<Eigen::Vector2d>& points,
                   const Pose2& initial, const CorrelativeOptions& o, At at) {
  MatchResult best;
  best.pose = initial;
  if (points.empty() || grid.empty()) return best;
  const double r = grid.resolution();
  const double step = angular_search_step(r, points);
  const int n_angles = static_cast<int>(std::ceil(o.angular_window / step));
  const int n_cells = static_cast<int>(std::ceil(o.linear_window / r));
  const int side = 2 * n_cells + 1;
  const double inv = 1.0 / static_cast<double>(points.size());
  std::vector<double> sums(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  best.score = -1.0;
  for (int a = -n_angles; a <= n_angles; ++a) {
    const double dyaw = a * step;
    const Pose2 rotated{initial.x, initial.y, wrap_angle(initial.yaw + dyaw)};
    std::fill(sums.begin(), sums.end(), 0.0);
    for (const auto& p : points) {
      const Eigen::Vector2i c = grid.cell(transform(rotated, p));
      double* sum = sums.data();
      for (int dy = -n_cells; dy <= n_cells; ++dy) {
        for (int dx = -n_cells; dx <= n_cells; ++dx) *sum++ += at(c.x() + dx, c.y() + dy);
      }
    }
    const double* sum = sums.data();
    for (int dy = -n_cells; dy <= n_cells; ++dy) {
      for (int dx = -n_cells; dx <= n_cells; ++dx) {
        const double penalty =
            std::hypot(dx * r, dy * r) * o.translation_cost + std::abs(dyaw) * o.rotation_cost;
        const double score = *sum++ * inv * std::exp(-penalty * penalty);
        if (score > best.score) {
          best.score = score;
          best.pose = Pose2{initial.x + dx * r, initial.y + dy * r, rotated.yaw};
        }
      }
    }
  }
  best.converged = true;
  return best;
}

}  // namespace

MatchResult match_correlative(const ProbabilityGrid& grid,
                              const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                              const CorrelativeOptions& o) {
  return search(grid, points, initial, o, [&](int x, int y) { return grid.probability(x, y); });
}

MatchResult match_correlative(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                              const Pose2& initial, const CorrelativeOptions& o) {
  return search(field, points, initial, o, [&](int x, int y) { return field.value(x, y); });
}

}  // namespace agrimap::afpcp
