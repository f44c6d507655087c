#include "edit/grid_edit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace agrimap::edit {
namespace {

using Eigen::Vector2d;

// [cells] where lane boundaries sit across the row. Not a multiple of 0.5 or of 1/sqrt(2), so
// that no cell centre of an axis-aligned or diagonal row lies on one, where rounding would
// split a straight row between two lanes.
constexpr double kLaneOffset = 0.618034;

// Distance from p to the segment a-b (all in cell units).
double segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// Cells of a width x height grid that the segment a-b passes through (Amanatides & Woo), after
// clipping it to the grid (Liang & Barsky) so that far-away points cost nothing.
void traverse(Vector2d a, Vector2d b, const GridGeometry& g, std::vector<std::size_t>& out) {
  const Vector2d d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x(), g.width - a.x(), a.y(), g.height - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return;
  }
  const Vector2d s = a + t0 * d, e = a + t1 * d, v = e - s;
  const auto cell = [](double x, int n) {
    return std::clamp(static_cast<int>(std::floor(x)), 0, n - 1);
  };
  int cx = cell(s.x(), g.width), cy = cell(s.y(), g.height);
  const int ex = cell(e.x(), g.width), ey = cell(e.y(), g.height);
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = v.x() > 0 ? 1 : (v.x() < 0 ? -1 : 0);
  const int step_y = v.y() > 0 ? 1 : (v.y() < 0 ? -1 : 0);
  double t_max_x = step_x ? ((step_x > 0 ? cx + 1 : cx) - s.x()) / v.x() : inf;
  double t_max_y = step_y ? ((step_y > 0 ? cy + 1 : cy) - s.y()) / v.y() : inf;
  const double dt_x = step_x ? 1.0 / std::abs(v.x()) : inf;
  const double dt_y = step_y ? 1.0 / std::abs(v.y()) : inf;
  for (int guard = 0; guard <= g.width + g.height + 2; ++guard) {
    if (!g.contains(cx, cy)) return;
    out.push_back(g.index(cx, cy));
    if (cx == ex && cy == ey) return;
    if (t_max_x < t_max_y) {
      cx += step_x;
      t_max_x += dt_x;
    } else {
      cy += step_y;
      t_max_y += dt_y;
    }
  }
}

// Cells whose centres lie within `radius` [cells] of the segment a-b.
void near_segment(const Vector2d& a, const Vector2d& b, double radius, const GridGeometry& g,
                  std::vector<std::size_t>& out) {
  const double lo_x = std::min(a.x(), b.x()) - radius, hi_x = std::max(a.x(), b.x()) + radius;
  const double lo_y = std::min(a.y(), b.y()) - radius, hi_y = std::max(a.y(), b.y()) + radius;
  if (hi_x < 0 || hi_y < 0 || lo_x > g.width || lo_y > g.height) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(lo_x - 0.5)));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::ceil(hi_x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo_y - 0.5)));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::ceil(hi_y)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (segment_distance(Vector2d(cx + 0.5, cy + 0.5), a, b) <= radius + 1e-9) {
        out.push_back(g.index(cx, cy));
      }
    }
  }
}

std::vector<std::size_t> stroke_cells(const std::vector<Vector2d>& points_map, double radius_m,
                                      const GridGeometry& g) {
  std::vector<std::size_t> cells;
  if (points_map.empty() || g.cell_count() == 0) return cells;
  std::vector<Vector2d> pts;
  for (const auto& p : points_map) pts.push_back(g.world_to_grid(p));
  const double radius = radius_m / g.resolution;
  if (pts.size() == 1) pts.push_back(pts[0]);  // a dab: a segment of length zero
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    traverse(pts[i], pts[i + 1], g, cells);
    near_segment(pts[i], pts[i + 1], radius, g, cells);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

// Even-odd rule.
bool inside(const std::vector<Vector2d>& poly, const Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vector2d& a = poly[i];
    const Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

ApplyResult paint(const std::vector<std::size_t>& cells, CellValue value, OccupancyGrid& grid) {
  ApplyResult r;
  r.covered = cells.size();
  const std::int8_t v = cell_value(value);
  for (const std::size_t i : cells) {
    if (grid.data[i] == v) continue;
    r.changes.push_back({i, grid.data[i], v});
    grid.data[i] = v;
  }
  return r;
}

ApplyResult close_gaps(const RowGapEdit& e, OccupancyGrid& grid) {
  ApplyResult r;
  const GridGeometry& g = grid.geometry;
  if (e.polygon.size() < 3 || g.cell_count() == 0) return r;
  std::vector<Vector2d> poly;
  for (const auto& p : e.polygon) poly.push_back(g.world_to_grid(p));
  Vector2d lo = poly[0], hi = poly[0];
  for (const auto& p : poly) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x())));
  const int x1 = std::min(g.width - 1, static_cast<int>(std::ceil(hi.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int y1 = std::min(g.height - 1, static_cast<int>(std::ceil(hi.y())));
  const double angle = e.direction.value_or(row_direction(e.polygon)) - g.origin.yaw;
  const Vector2d along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
  std::map<long, std::vector<std::pair<double, std::size_t>>> lanes;  // lane -> (u, cell)
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const Vector2d c(cx + 0.5, cy + 0.5);
      if (!inside(poly, c)) continue;
      ++r.covered;
      const long lane = static_cast<long>(std::floor(c.dot(across) + kLaneOffset));
      lanes[lane].push_back({c.dot(along), g.index(cx, cy)});
    }
  }
  const double max_cells = e.max_gap / g.resolution + 1e-9;
  const std::int8_t full = cell_value(CellValue::kOccupied);
  for (auto& [lane, cells] : lanes) {
    std::sort(cells.begin(), cells.end());
    std::size_t last = cells.size();  // index in `cells` of the last occupied cell
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (grid.data[cells[k].second] < kOccupiedThreshold) continue;
      if (last != cells.size() && k > last + 1 &&
          cells[k].first - cells[last].first - 1.0 <= max_cells) {
        for (std::size_t m = last + 1; m < k; ++m) {
          const std::size_t i = cells[m].second;
          r.changes.push_back({i, grid.data[i], full});
          grid.data[i] = full;
        }
      }
      last = k;
    }
  }
  return r;
}

}  // namespace

std::int8_t cell_value(CellValue v) {
  switch (v) {
    case CellValue::kOccupied:
      return 100;
    case CellValue::kFree:
      return 0;
    case CellValue::kUnknown:
      break;
  }
  return OccupancyGrid::kUnknown;
}

const char* value_name(CellValue v) {
  switch (v) {
    case CellValue::kOccupied:
      return "occupied";
    case CellValue::kFree:
      return "free";
    case CellValue::kUnknown:
      break;
  }
  return "unknown";
}

std::optional<CellValue> parse_value_name(const std::string& name) {
  for (CellValue v : {CellValue::kOccupied, CellValue::kFree, CellValue::kUnknown}) {
    if (name == value_name(v)) return v;
  }
  return std::nullopt;
}

const char* kind_name(const EditOp& op) {
  if (std::holds_alternative<StrokeEdit>(op)) return "stroke";
  if (std::holds_alternative<LineEdit>(op)) return "line";
  if (const auto* l = std::get_if<LaneEdit>(&op)) return lane_kind_name(l->op);
  if (const auto* c = std::get_if<PoseConstraintEdit>(&op)) {
    return c->kind == PoseConstraintEdit::Kind::kAdd ? "add_constraint" : "remove_constraint";
  }
  return "close_row_gaps";
}

std::string describe(const Edit& e) {
  return std::string(kind_name(e.op)) + " on '" + e.product + "'";
}

double row_direction(const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 2) return 0.0;
  // Area moments about the first vertex (shoelace sums), then about the centroid.
  double a = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector2d p = polygon[i] - polygon[0];
    const Vector2d q = polygon[(i + 1) % polygon.size()] - polygon[0];
    const double cr = p.x() * q.y() - q.x() * p.y();
    a += cr / 2;
    sx += (p.x() + q.x()) * cr / 6;
    sy += (p.y() + q.y()) * cr / 6;
    sxx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cr / 12;
    syy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cr / 12;
    sxy += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * cr / 24;
  }
  double longest = 0.0;
  Vector2d edge = Vector2d::UnitX();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector2d d = polygon[(i + 1) % polygon.size()] - polygon[i];
    if (d.norm() > longest) longest = d.norm(), edge = d;
  }
  double angle;
  if (std::abs(a) <= 1e-12 * std::max(1.0, longest * longest)) {
    angle = std::atan2(edge.y(), edge.x());  // degenerate (no area): its longest edge
  } else {
    const double cx = sx / a, cy = sy / a;
    const double vxx = sxx / a - cx * cx, vyy = syy / a - cy * cy, vxy = sxy / a - cx * cy;
    angle = 0.5 * std::atan2(2 * vxy, vxx - vyy);
  }
  if (angle > M_PI / 2) angle -= M_PI;
  if (angle <= -M_PI / 2) angle += M_PI;
  return angle;
}

ApplyResult apply_edit(const EditOp& op, OccupancyGrid& grid) {
  if (const auto* s = std::get_if<StrokeEdit>(&op)) {
    return paint(stroke_cells(s->points, s->radius, grid.geometry), s->value, grid);
  }
  if (const auto* l = std::get_if<LineEdit>(&op)) {
    return paint(stroke_cells({l->from, l->to}, l->radius, grid.geometry), l->value, grid);
  }
  if (const auto* g = std::get_if<RowGapEdit>(&op)) return close_gaps(*g, grid);
  return {};
}

void revert_changes(const std::vector<CellChange>& changes, OccupancyGrid& grid) {
  for (auto it = changes.rbegin(); it != changes.rend(); ++it) grid.data[it->index] = it->before;
}

}  // namespace agrimap::edit
