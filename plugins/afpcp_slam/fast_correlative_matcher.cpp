#include "fast_correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry2d.h"

namespace agrimap::afpcp {

PrecomputedGrids::PrecomputedGrids(const ProbabilityGrid& grid, int depth)
    : PrecomputedGrids(ScoreField::probability(grid), depth) {}

PrecomputedGrids::PrecomputedGrids(ScoreField field, int depth) : field_(std::move(field)) {
  for (int k = 0; k < depth; ++k) {
    Level l;
    l.offset = (1 << k) - 1;
    l.width = field_.width() + l.offset;
    l.height = field_.height() + l.offset;
    l.cells.assign(static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height),
                   field_.outside());
    const int h = k == 0 ? 0 : 1 << (k - 1);
    for (int y = 0; y < l.height; ++y) {
      for (int x = 0; x < l.width; ++x) {
        const int cx = x - l.offset, cy = y - l.offset;
        float v;
        if (k == 0) {
          v = field_.value(cx, cy);
        } else {
          v = std::max({value(k - 1, cx, cy), value(k - 1, cx + h, cy), value(k - 1, cx, cy + h),
                        value(k - 1, cx + h, cy + h)});
        }
        l.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                static_cast<std::size_t>(x)] = v;
      }
    }
    levels_.push_back(std::move(l));
  }
}

float PrecomputedGrids::value(int k, int cx, int cy) const {
  const Level& l = levels_[static_cast<std::size_t>(k)];
  const int x = cx + l.offset, y = cy + l.offset;
  if (x < 0 || y < 0 || x >= l.width || y >= l.height) return field_.outside();
  return l.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                 static_cast<std::size_t>(x)];
}

namespace {

struct Candidate {
  int angle;   // index into the rotated scans
  int dx, dy;  // [cells] lowest offset the candidate covers
  double score;
};

}  // namespace

MatchResult match_branch_and_bound(const PrecomputedGrids& grids,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                   const BranchAndBoundOptions& o) {
  MatchResult best;
  best.pose = initial;
  const ScoreField& grid = grids.field();
  if (points.empty() || grid.empty() || grids.depth() < 1) return best;
  const double r = grid.resolution();
  const double step = angular_search_step(r, points);
  const int n_angles = static_cast<int>(std::ceil(o.angular_window / step));
  const int n_cells = static_cast<int>(std::ceil(o.linear_window / r));
  // Discretised scans, one per yaw.
  std::vector<std::vector<Eigen::Vector2i>> scans;
  std::vector<double> yaws;
  for (int a = -n_angles; a <= n_angles; ++a) {
    const Pose2 p{initial.x, initial.y, wrap_angle(initial.yaw + a * step)};
    std::vector<Eigen::Vector2i> cells;
    cells.reserve(points.size());
    for (const auto& q : points) cells.push_back(grid.cell(transform(p, q)));
    scans.push_back(std::move(cells));
    yaws.push_back(p.yaw);
  }
  const double inv = 1.0 / static_cast<double>(points.size());
  // Offset [cells] nearest 0 among [lo, lo + w - 1] (clipped to the window).
  auto nearest = [&](int lo, int w) {
    const int hi = std::min(lo + w - 1, n_cells);
    return lo > 0 ? lo : (hi < 0 ? -hi : 0);
  };
  const bool priced = o.translation_cost > 0.0 || o.rotation_cost > 0.0;
  auto score = [&](int k, const Candidate& c) {
    double s = 0.0;
    for (const auto& cell : scans[static_cast<std::size_t>(c.angle)]) {
      s += grids.value(k, cell.x() + c.dx, cell.y() + c.dy);
    }
    s *= inv;
    if (priced) {
      const int w = 1 << k;
      const double t = r * std::hypot(nearest(c.dx, w), nearest(c.dy, w));
      const double penalty =
          t * o.translation_cost +
          std::abs(angle_difference(yaws[static_cast<std::size_t>(c.angle)], initial.yaw)) *
              o.rotation_cost;
      s *= std::exp(-penalty * penalty);
    }
    return s;
  };
  const int top = grids.depth() - 1;
  const int w_top = 1 << top;
  std::vector<Candidate> roots;
  for (std::size_t a = 0; a < scans.size(); ++a) {
    for (int dy = -n_cells; dy <= n_cells; dy += w_top) {
      for (int dx = -n_cells; dx <= n_cells; dx += w_top) {
        Candidate c{static_cast<int>(a), dx, dy, 0.0};
        c.score = score(top, c);
        roots.push_back(c);
      }
    }
  }
  double best_score = o.min_score;
  bool found = false;
  Candidate winner{};
  std::function<void(int, std::vector<Candidate>&)> search = [&](int k,
                                                                 std::vector<Candidate>& cands) {
    std::sort(cands.begin(), cands.end(),
              [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (const Candidate& c : cands) {
      if (c.score <= best_score) break;  // sorted: no later candidate can win either
      if (k == 0) {
        best_score = c.score, winner = c, found = true;
        continue;
      }
      const int h = 1 << (k - 1);
      std::vector<Candidate> children;
      for (int oy : {0, h}) {
        for (int ox : {0, h}) {
          Candidate child{c.angle, c.dx + ox, c.dy + oy, 0.0};
          if (child.dx > n_cells || child.dy > n_cells) continue;
          child.score = score(k - 1, child);
          children.push_back(child);
        }
      }
      search(k - 1, children);
    }
  };
  search(top, roots);
  if (!found) return best;
  best.pose = Pose2{initial.x + winner.dx * r, initial.y + winner.dy * r,
                    yaws[static_cast<std::size_t>(winner.angle)]};
  best.score = best_score;
  best.converged = true;
  return best;
}

}  // namespace agrimap::afpcp
