#include "workbench/lane_tool.h"

#include <QPainter>
#include <QPainterPath>
#include <map>

#include "eval/path_metrics.h"

namespace agrimap::workbench {
namespace {

Eigen::Vector2d vec(QPointF p) { return {p.x(), p.y()}; }
QPointF pt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

QPen cosmetic(QColor c, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
  pen.setCosmetic(true);
  return pen;
}

}  // namespace

LaneTool::LaneTool(const LaneToolSettings& s, const LaneScene& scene, EditSink sink, Snap snap)
    : settings_(s), scene_(scene), sink_(std::move(sink)), snap_(std::move(snap)) {}

std::optional<LaneNode> LaneTool::node_at(const render::MapView& v, QPointF map,
                                          double pixels) const {
  std::optional<LaneNode> best;
  double d = pixels / v.scale();
  for (const auto& n : scene_.graph.nodes()) {
    const double e = (n.position - vec(map)).norm();
    if (e <= d) d = e, best = n;
  }
  return best;
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> LaneTool::edge_at(
    const render::MapView& v, QPointF map, double pixels) const {
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> best;
  double d = pixels / v.scale();
  const auto nodes = scene_.graph.nodes();
  std::map<std::uint64_t, Eigen::Vector2d> at;
  for (const auto& n : nodes) at[n.id] = n.position;
  for (const auto& e : scene_.graph.edges()) {
    const auto &a = at[e.start_id], &b = at[e.end_id];
    const double x = eval::distance_to_polyline(vec(map), {a, b});
    if (x <= d) d = x, best = std::pair{a, b};
  }
  return best;
}

void LaneTool::press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) {
  hover_ = map;
  no_snap_ = mods & Qt::ShiftModifier;
  if (settings_.mode == LaneMode::kMove) dragged_ = node_at(v, map);
}

void LaneTool::move(render::MapView& v, QPointF map, bool) {
  hover_ = map;
  v.update();
}

void LaneTool::release(render::MapView& v, QPointF map) {
  const Eigen::Vector2d p = vec(map);
  const double tol = edit::kLaneTolerance;
  switch (settings_.mode) {
    case LaneMode::kMove: {
      if (!dragged_) return;
      Eigen::Vector2d to = p;
      if (!no_snap_ && snap_ && settings_.snap_radius > 0) {
        if (auto s = snap_(p, settings_.snap_radius)) to = *s;
      }
      const Eigen::Vector2d from = dragged_->position;
      dragged_.reset();
      if ((to - from).norm() * v.scale() < 1.0) return;  // a click, not a drag
      sink_(edit::LaneEdit{edit::LaneMoveNode{from, to}, tol});
      return;
    }
    case LaneMode::kAddNode:
      sink_(edit::LaneEdit{edit::LaneAddNode{p}, tol});
      return;
    case LaneMode::kDeleteNode:
      if (auto n = node_at(v, map)) sink_(edit::LaneEdit{edit::LaneDeleteNode{n->position}, tol});
      return;
    case LaneMode::kAddEdge: {
      auto n = node_at(v, map);
      if (!n) return;
      if (!first_) {
        first_ = n->position;
      } else {
        const Eigen::Vector2d a = *first_;
        first_.reset();
        if (a != n->position) sink_(edit::LaneEdit{edit::LaneAddEdge{a, n->position}, tol});
      }
      v.update();
      return;
    }
    case LaneMode::kStartGoal:
      if (!first_) {
        first_ = p;
      } else {
        const Eigen::Vector2d a = *first_;
        first_.reset();
        sink_(edit::LaneEdit{edit::LaneRoutePoints{a, p}, tol});
      }
      v.update();
      return;
    default:
      edge_edit(v, map);
  }
}

void LaneTool::edge_edit(const render::MapView& v, QPointF map) {
  auto e = edge_at(v, map);
  if (!e) return;
  const auto [a, b] = *e;
  const double tol = edit::kLaneTolerance;
  switch (settings_.mode) {
    case LaneMode::kDeleteEdge:
      sink_(edit::LaneEdit{edit::LaneDeleteEdge{a, b}, tol});
      break;
    case LaneMode::kSplitEdge:
      sink_(edit::LaneEdit{edit::LaneSplitEdge{a, b, vec(map)}, tol});
      break;
    case LaneMode::kBlockEdge: {
      bool blocked = false;  // toggles: the state of the edge clicked
      std::map<std::uint64_t, Eigen::Vector2d> at;
      for (const auto& n : scene_.graph.nodes()) at[n.id] = n.position;
      for (const auto& x : scene_.graph.edges()) {
        const Eigen::Vector2d &s = at[x.start_id], &t = at[x.end_id];
        if ((s == a && t == b) || (s == b && t == a)) blocked = blocked || x.edge.blocked;
      }
      sink_(edit::LaneEdit{edit::LaneBlockEdge{a, b, !blocked}, tol});
      break;
    }
    case LaneMode::kCostEdge:
      sink_(edit::LaneEdit{edit::LaneEdgeCost{a, b, settings_.cost_factor}, tol});
      break;
    default:
      break;
  }
}

void LaneTool::key(render::MapView& v, int key) {
  if (key == Qt::Key_Escape) reset(), v.update();
}

void LaneTool::reset() {
  first_.reset();
  dragged_.reset();
}

void LaneTool::paint(QPainter& p, const render::MapView& v) const {
  const double r = 5.0 / v.scale();  // 5 px
  p.setBrush(Qt::NoBrush);
  if (dragged_) {
    p.setPen(cosmetic(QColor(255, 255, 255), 1.5, Qt::DashLine));
    p.drawLine(pt(dragged_->position), hover_);
    p.drawEllipse(hover_, r, r);
  }
  if (first_) {
    p.setPen(cosmetic(QColor(255, 220, 0), 2));
    p.drawLine(pt(*first_), hover_);
    p.drawEllipse(pt(*first_), r, r);
  }
}

void draw_lane_graph(QPainter& p, const render::MapView& v, const LaneScene& scene) {
  const auto nodes = scene.graph.nodes();
  if (nodes.empty() && scene.lanes.empty()) return;
  std::map<std::uint64_t, QPointF> at;
  for (const auto& n : nodes) at[n.id] = pt(n.position);
  p.setBrush(Qt::NoBrush);
  for (const auto& e : scene.graph.edges()) {
    if (e.edge.blocked) {
      p.setPen(cosmetic(QColor(230, 30, 30), 3, Qt::DashLine));
    } else if (e.edge.cost_factor != 1.0) {
      p.setPen(cosmetic(QColor(255, 150, 0), 3));
    } else {
      p.setPen(cosmetic(QColor(170, 170, 190), 1.5));
    }
    p.drawLine(at[e.start_id], at[e.end_id]);
  }
  p.setPen(cosmetic(QColor(40, 230, 90, 200), 4));
  for (const auto& lane : scene.lanes) {
    QPolygonF poly;
    for (const auto& q : lane) poly << pt(q);
    p.drawPolyline(poly);
  }
  const double r = 2.0 / v.scale();  // 2 px
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(90, 160, 255));
  for (const auto& n : nodes) p.drawEllipse(pt(n.position), r, r);
}

}  // namespace agrimap::workbench
