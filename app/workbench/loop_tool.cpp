#include "workbench/loop_tool.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "eval/path_metrics.h"

namespace agrimap::workbench {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kPickPixels = 7.0;

Eigen::Vector2d vec(QPointF p) { return {p.x(), p.y()}; }
QPointF pt(const Pose2& p) { return {p.x, p.y}; }

QPen cosmetic(QColor c, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
  pen.setCosmetic(true);
  return pen;
}

QString tr(const char* text) { return QCoreApplication::translate("LoopTool", text); }

void draw_scan(QPainter& p, const render::MapView& v, const std::vector<Eigen::Vector2d>& scan,
               const Pose2& pose, QColor colour) {
  const double r = 1.8 / v.scale();
  p.setPen(Qt::NoPen);
  p.setBrush(colour);
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const auto& q : scan) {
    p.drawEllipse(QPointF(pose.x + c * q.x() - s * q.y(), pose.y + s * q.x() + c * q.y()), r, r);
  }
}

}  // namespace

LoopTool::LoopTool(EditSink sink, Status status)
    : sink_(std::move(sink)), status_(std::move(status)) {}

void LoopTool::set_graph(std::shared_ptr<const PoseGraph2D> graph) {
  if (graph == graph_) return;
  graph_ = std::move(graph);
  reset();
}

int LoopTool::link_at(const render::MapView& v, QPointF map) const {
  if (!graph_) return -1;
  int best = -1;
  double d = kPickPixels / v.scale();
  for (std::size_t i = 0; i < graph_->links.size(); ++i) {
    const auto& l = graph_->links[i];
    const Pose2& a = graph_->nodes[static_cast<std::size_t>(l.node)].pose;
    const Pose2& b = graph_->submaps[static_cast<std::size_t>(l.submap)].pose;
    const double e = eval::distance_to_polyline(vec(map), {{a.x, a.y}, {b.x, b.y}});
    if (e <= d) d = e, best = static_cast<int>(i);
  }
  return best;
}

int LoopTool::node_at(const render::MapView& v, QPointF map) const {
  if (!graph_) return -1;
  int best = -1;
  double d = kPickPixels / v.scale();
  for (std::size_t j = 0; j < graph_->nodes.size(); ++j) {
    const double e = (vec(map) - vec(pt(graph_->nodes[j].pose))).norm();
    if (e <= d) d = e, best = static_cast<int>(j);
  }
  return best;
}

void LoopTool::press(render::MapView& v, QPointF map, Qt::KeyboardModifiers) {
  drag_from_.reset();
  if (picked_) {  // a press on the picked scan's pose or near it starts a drag
    if ((vec(map) - vec(pt(placed_))).norm() * v.scale() < 40.0) drag_from_ = map;
    if (drag_from_) return;
  }
  if (const int l = link_at(v, map); l >= 0 && !picked_) {
    reject(l);
  } else if (const int n = node_at(v, map); n >= 0) {
    pick(n);
    drag_from_ = map;
  }
  v.update();
}

void LoopTool::move(render::MapView& v, QPointF map, bool dragging) {
  if (!dragging || !drag_from_ || !picked_) return;
  const QPointF d = map - *drag_from_;
  drag_from_ = map;
  place({placed_.x + d.x(), placed_.y + d.y(), placed_.yaw});
  v.update();
}

void LoopTool::release(render::MapView& v, QPointF) {
  drag_from_.reset();
  v.update();
}

void LoopTool::key(render::MapView& v, int key) {
  const bool shift = QGuiApplication::keyboardModifiers() & Qt::ShiftModifier;
  const double step = (shift ? 5.0 : 1.0) * kDegree;
  if (key == Qt::Key_Escape) reset();
  if (key == Qt::Key_Q && picked_) place({placed_.x, placed_.y, wrap_angle(placed_.yaw + step)});
  if (key == Qt::Key_E && picked_) place({placed_.x, placed_.y, wrap_angle(placed_.yaw - step)});
  if (key == Qt::Key_M) match();
  if (key == Qt::Key_Return || key == Qt::Key_Enter) accept();
  v.update();
}

bool LoopTool::pick(int node) {
  if (!graph_ || node < 0 || static_cast<std::size_t>(node) >= graph_->nodes.size()) return false;
  picked_ = node;
  const auto& n = graph_->nodes[static_cast<std::size_t>(node)];
  scan_ = graph_->matcher ? graph_->matcher->scan(n.stamp) : std::vector<Eigen::Vector2d>{};
  placed_ = n.pose;
  result_.reset();
  choose_target();
  say(tr("scan at %1 s picked: drag it where it belongs, Q / E turn it, M matches")
          .arg(n.stamp, 0, 'f', 3));
  return true;
}

void LoopTool::place(const Pose2& pose) {
  if (!picked_) return;
  placed_ = pose;
  result_.reset();
  choose_target();
}

void LoopTool::choose_target() {
  target_ = -1;
  if (!graph_ || !picked_) return;
  const auto& own = graph_->nodes[static_cast<std::size_t>(*picked_)].submaps;
  double best = INFINITY;
  for (std::size_t s = 0; s < graph_->submaps.size(); ++s) {
    if (std::find(own.begin(), own.end(), static_cast<int>(s)) != own.end()) continue;
    const Pose2& o = graph_->submaps[s].pose;
    const double d = std::hypot(o.x - placed_.x, o.y - placed_.y);
    if (d < best) best = d, target_ = static_cast<int>(s);
  }
}

bool LoopTool::match() {
  if (!graph_ || !picked_ || target_ < 0 || !graph_->matcher) return false;
  const auto& sm = graph_->submaps[static_cast<std::size_t>(target_)];
  const auto& n = graph_->nodes[static_cast<std::size_t>(*picked_)];
  auto m = graph_->matcher->match(n.stamp, sm.stamp, compose(inverse(sm.pose), placed_));
  if (!m.ok()) {
    say(tr("no match: %1").arg(QString::fromStdString(m.error())));
    return false;
  }
  result_ = *m;
  say(tr("matched onto the submap of %1 s, score %2: Enter accepts, Esc drops")
          .arg(sm.stamp, 0, 'f', 3)
          .arg(m->score, 0, 'f', 3));
  return true;
}

bool LoopTool::accept() {
  if (!result_ || !picked_ || target_ < 0) return false;
  const auto& sm = graph_->submaps[static_cast<std::size_t>(target_)];
  PoseConstraintEdit e;
  e.node_stamp = graph_->nodes[static_cast<std::size_t>(*picked_)].stamp;
  e.submap_stamp = sm.stamp;
  e.guess = compose(inverse(sm.pose), placed_);
  reset();
  sink_(e);
  return true;
}

bool LoopTool::reject(int link) {
  if (!graph_ || link < 0 || static_cast<std::size_t>(link) >= graph_->links.size()) return false;
  const auto& l = graph_->links[static_cast<std::size_t>(link)];
  if (l.origin != PoseGraph2D::Link::Origin::kAutomatic || l.rejected) return false;
  PoseConstraintEdit e;
  e.kind = PoseConstraintEdit::Kind::kRemove;
  e.node_stamp = graph_->nodes[static_cast<std::size_t>(l.node)].stamp;
  e.submap_stamp = graph_->submaps[static_cast<std::size_t>(l.submap)].stamp;
  sink_(e);
  return true;
}

void LoopTool::reset() {
  picked_.reset();
  scan_.clear();
  target_ = -1;
  result_.reset();
  drag_from_.reset();
}

void LoopTool::paint(QPainter& p, const render::MapView& v) const {
  if (!graph_) return;
  p.setBrush(Qt::NoBrush);
  for (const auto& l : graph_->links) {
    QColor c = l.origin == PoseGraph2D::Link::Origin::kManual ? QColor(230, 60, 220)
                                                              : QColor(40, 200, 230);
    if (l.rejected) c = QColor(150, 150, 150);
    const bool manual = l.origin == PoseGraph2D::Link::Origin::kManual;
    p.setPen(cosmetic(c,
                      manual       ? 3.0
                      : l.rejected ? 1.5
                                   : 2.0,
                      l.rejected ? Qt::DashLine : Qt::SolidLine));
    const QPointF a = pt(graph_->nodes[static_cast<std::size_t>(l.node)].pose);
    p.drawLine(a, pt(graph_->submaps[static_cast<std::size_t>(l.submap)].pose));
    // A ring at the closed pose: a closure onto a submap that starts nearby is a short line.
    const double r = 4.0 / v.scale();
    p.drawEllipse(a, r, r);
  }
  // Scores beside the lines, in pixels (the painter is in map metres).
  if (graph_->links.size() <= 300) {
    p.save();
    p.resetTransform();
    p.setPen(QColor(230, 230, 230));
    for (const auto& l : graph_->links) {
      const Pose2& a = graph_->nodes[static_cast<std::size_t>(l.node)].pose;
      const Pose2& b = graph_->submaps[static_cast<std::size_t>(l.submap)].pose;
      const QPointF mid = v.to_widget(QPointF((a.x + b.x) / 2, (a.y + b.y) / 2));
      p.drawText(mid + QPointF(4, -4), QString::number(l.score, 'f', 2));
    }
    p.restore();
  }
  if (!picked_) return;
  draw_scan(p, v, scan_, placed_, QColor(255, 150, 0));
  if (target_ >= 0) {
    const double r = 8.0 / v.scale();
    p.setBrush(Qt::NoBrush);
    p.setPen(cosmetic(QColor(255, 150, 0), 2, Qt::DashLine));
    const QPointF o = pt(graph_->submaps[static_cast<std::size_t>(target_)].pose);
    p.drawEllipse(o, r, r);
    p.drawLine(pt(placed_), o);
  }
  if (result_ && target_ >= 0) {
    const Pose2 at =
        compose(graph_->submaps[static_cast<std::size_t>(target_)].pose, result_->relative);
    draw_scan(p, v, scan_, at, QColor(40, 230, 90));
  }
}

}  // namespace agrimap::workbench
