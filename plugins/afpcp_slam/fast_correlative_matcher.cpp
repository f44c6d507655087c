#include "fast_correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry2d.h"

namespace agrimap::afpcp {

PrecomputedGrids::PrecomputedGrids(const ProbabilityGrid& grid, int depth)
    : PrecomputedGrids(ScoreField::probability(grid), depth) {}

PrecomputedGrids::PrecomputedGrids(const ScoreField& field, int depth)
    : PrecomputedGrids(field, depth, field.cells()) {}

PrecomputedGrids::PrecomputedGrids(const ScoreField& field, int depth, const CellBox& region) {
  assign(field, depth, region);
}

void PrecomputedGrids::assign(const ScoreField& field, int depth, const CellBox& region) {
  resolution_ = field.resolution();
  origin_ = field.origin();
  x0_ = region.x0, y0_ = region.y0;
  outside_ = field.outside();
  field_empty_ = field.empty();
  levels_.resize(static_cast<std::size_t>(std::max(0, depth)));  // keeps the levels' storage
  if (depth < 1) return;
  auto size = [](Level& l, int w, int h) {
    l.width = w, l.height = h;
    l.cells.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  };
  Level& base = levels_.front();
  size(base, std::max(0, region.x1 - region.x0), std::max(0, region.y1 - region.y0));
  for (int y = 0; y < base.height; ++y) {
    float* o = base.cells.data() + static_cast<std::size_t>(y) * base.width;
    for (int x = 0; x < base.width; ++x) o[x] = field.value(x0_ + x, y0_ + y);
  }
  // Level k from level k - 1 (h = 2^(k-1)): the maximum of the cells c and c + h, first along
  // x, then along y. Level k starts h cells lower than level k - 1, so in array coordinates
  // the two cells are x - h and x of the level below; what lies beyond is the outside value.
  for (std::size_t k = 1; k < levels_.size(); ++k) {
    const Level& p = levels_[k - 1];
    Level& l = levels_[k];
    const int h = 1 << (k - 1);
    l.offset = (1 << k) - 1;
    size(l, p.width + h, p.height + h);
    rows_.resize(static_cast<std::size_t>(l.width) * static_cast<std::size_t>(p.height));
    for (int y = 0; y < p.height; ++y) {
      const float* in = p.cells.data() + static_cast<std::size_t>(y) * p.width;
      float* o = rows_.data() + static_cast<std::size_t>(y) * l.width;
      const int own = std::min(h, p.width);  // below: only cell x; [own, h): neither
      for (int x = 0; x < own; ++x) o[x] = std::max(outside_, in[x]);
      for (int x = own; x < h; ++x) o[x] = outside_;
      for (int x = h; x < p.width; ++x) o[x] = std::max(in[x - h], in[x]);
      for (int x = std::max(h, p.width); x < l.width; ++x) o[x] = std::max(in[x - h], outside_);
    }
    for (int y = 0; y < l.height; ++y) {
      const float* a = y >= h ? rows_.data() + static_cast<std::size_t>(y - h) * l.width : nullptr;
      const float* b =
          y < p.height ? rows_.data() + static_cast<std::size_t>(y) * l.width : nullptr;
      float* o = l.cells.data() + static_cast<std::size_t>(y) * l.width;
      if (a && b) {
        for (int x = 0; x < l.width; ++x) o[x] = std::max(a[x], b[x]);
      } else if (a || b) {
        const float* one = a ? a : b;
        for (int x = 0; x < l.width; ++x) o[x] = std::max(one[x], outside_);
      } else {
        std::fill(o, o + l.width, outside_);
      }
    }
  }
}

double PrecomputedGrids::sum(int k, const std::vector<Eigen::Vector2i>& cells, int dx,
                             int dy) const {
  const Level& l = levels_[static_cast<std::size_t>(k)];
  const int ox = dx - x0_ + l.offset, oy = dy - y0_ + l.offset;
  const float* data = l.cells.data();
  const auto w = static_cast<unsigned>(l.width), h = static_cast<unsigned>(l.height);
  double s = 0.0;
  for (const auto& c : cells) {
    // One unsigned comparison per axis also rejects negative coordinates.
    const auto x = static_cast<unsigned>(c.x() + ox), y = static_cast<unsigned>(c.y() + oy);
    s += x < w && y < h ? data[static_cast<std::size_t>(y) * w + x] : outside_;
  }
  return s;
}

Eigen::Vector2i PrecomputedGrids::cell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
}

namespace {

struct Candidate {
  int angle;   // index into the rotated scans
  int dx, dy;  // [cells] lowest offset the candidate covers
  double score;
};

// The scan discretised at every yaw of the window, and the window's half width in cells.
struct RotatedScans {
  std::vector<std::vector<Eigen::Vector2i>> cells;
  std::vector<double> yaws;
  int n_cells = 0;
};

template <typename CellOf>
RotatedScans rotate_scans(double resolution, const std::vector<Eigen::Vector2d>& points,
                          const Pose2& initial, const BranchAndBoundOptions& o, CellOf cell_of) {
  RotatedScans out;
  const double step = angular_search_step(resolution, points);
  const int n_angles = static_cast<int>(std::ceil(o.angular_window / step));
  out.n_cells = static_cast<int>(std::ceil(o.linear_window / resolution));
  for (int a = -n_angles; a <= n_angles; ++a) {
    const Pose2 p{initial.x, initial.y, wrap_angle(initial.yaw + a * step)};
    std::vector<Eigen::Vector2i> cells;
    cells.reserve(points.size());
    for (const auto& q : points) cells.push_back(cell_of(transform(p, q)));
    out.cells.push_back(std::move(cells));
    out.yaws.push_back(p.yaw);
  }
  return out;
}

template <typename Lattice>
CellBox region_of(const Lattice& lattice, const std::vector<Eigen::Vector2d>& points,
                  const Pose2& initial, const BranchAndBoundOptions& o, int depth) {
  if (points.empty() || depth < 1) return {};
  const RotatedScans rs = rotate_scans(lattice.resolution(), points, initial, o,
                                       [&](const Eigen::Vector2d& p) { return lattice.cell(p); });
  Eigen::Vector2i lo = rs.cells.front().front(), hi = lo;
  for (const auto& scan : rs.cells) {
    for (const auto& c : scan) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
  // Offsets run from -n_cells to n_cells, and a top-level candidate covers 2^(depth-1) cells
  // from its offset on.
  const int below = rs.n_cells, above = rs.n_cells + (1 << (depth - 1));
  return {lo.x() - below, lo.y() - below, hi.x() + above, hi.y() + above};
}

}  // namespace

CellBox search_region(const ScoreField& field, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& initial, const BranchAndBoundOptions& o, int depth) {
  return region_of(field, points, initial, o, depth);
}

CellBox search_region(const ProbabilityGrid& grid, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& initial, const BranchAndBoundOptions& o, int depth) {
  return region_of(grid, points, initial, o, depth);
}

MatchResult match_branch_and_bound(const PrecomputedGrids& grids,
                                   const std::vector<Eigen::Vector2d>& points, const Pose2& initial,
                                   const BranchAndBoundOptions& o, const Exclusion* excluded) {
  MatchResult best;
  best.pose = initial;
  if (points.empty() || grids.empty() || grids.depth() < 1) return best;
  const double r = grids.resolution();
  const RotatedScans rotated =
      rotate_scans(r, points, initial, o, [&](const Eigen::Vector2d& p) { return grids.cell(p); });
  const auto& scans = rotated.cells;
  const auto& yaws = rotated.yaws;
  const int n_cells = rotated.n_cells;
  const double inv = 1.0 / static_cast<double>(points.size());
  // Offset [cells] nearest 0 among [lo, lo + w - 1] (clipped to the window).
  auto nearest = [&](int lo, int w) {
    const int hi = std::min(lo + w - 1, n_cells);
    return lo > 0 ? lo : (hi < 0 ? -hi : 0);
  };
  const bool priced = o.translation_cost > 0.0 || o.rotation_cost > 0.0;
  auto score = [&](int k, const Candidate& c) {
    double s = grids.sum(k, scans[static_cast<std::size_t>(c.angle)], c.dx, c.dy) * inv;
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
  auto allowed = [&](const Candidate& c) {
    if (!excluded) return true;
    const double x = initial.x + c.dx * r, y = initial.y + c.dy * r;
    const double yaw = yaws[static_cast<std::size_t>(c.angle)];
    return std::none_of(excluded->poses.begin(), excluded->poses.end(), [&](const Pose2& e) {
      return std::hypot(x - e.x, y - e.y) < excluded->radius &&
             std::abs(angle_difference(yaw, e.yaw)) < excluded->angle;
    });
  };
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
        if (!allowed(c)) continue;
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
