#include "workbench/gap_tools.h"

#include <QPainter>
#include <QPainterPath>

namespace agrimap::workbench {
namespace {

Eigen::Vector2d vec(QPointF p) { return {p.x(), p.y()}; }

// A pen as wide as the brush [m], or 2 px when the radius is zero.
QPen brush_pen(const ToolSettings& s) {
  QColor c = preview_colour(s.value);
  c.setAlpha(140);
  QPen pen(c, 2 * s.radius, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  if (s.radius <= 0.0) {
    pen.setWidth(2);
    pen.setCosmetic(true);
  }
  return pen;
}

}  // namespace

QColor preview_colour(edit::CellValue v) {
  switch (v) {
    case edit::CellValue::kOccupied:
      return QColor(255, 140, 0);
    case edit::CellValue::kFree:
      return QColor(40, 200, 255);
    case edit::CellValue::kUnknown:
      break;
  }
  return QColor(200, 80, 200);
}

void BrushTool::press(render::MapView&, QPointF map, Qt::KeyboardModifiers) { points_ = {map}; }

void BrushTool::move(render::MapView& v, QPointF map, bool dragging) {
  hover_ = map;
  // A point every pixel or so is plenty: finer only costs cells already covered.
  if (dragging && !points_.empty() && QLineF(points_.back(), map).length() * v.scale() >= 1.0) {
    points_.push_back(map);
  }
}

void BrushTool::release(render::MapView&, QPointF map) {
  if (points_.empty()) return;
  if (points_.back() != map) points_.push_back(map);
  edit::StrokeEdit e;
  for (const auto& p : points_) e.points.push_back(vec(p));
  e.radius = settings_.radius;
  e.value = settings_.value;
  points_.clear();
  sink_(std::move(e));
}

void BrushTool::paint(QPainter& p, const render::MapView&) const {
  p.setPen(brush_pen(settings_));
  if (points_.size() == 1) {
    p.drawPoint(points_[0]);
  } else if (points_.size() > 1) {
    p.drawPolyline(points_.data(), static_cast<int>(points_.size()));
  }
  // The brush outline under the cursor.
  QPen ring(preview_colour(settings_.value), 1);
  ring.setCosmetic(true);
  p.setPen(ring);
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(hover_, settings_.radius, settings_.radius);
}

void LineTool::press(render::MapView&, QPointF map, Qt::KeyboardModifiers) {
  active_ = true;
  from_ = to_ = map;
}

void LineTool::move(render::MapView&, QPointF map, bool dragging) {
  if (dragging && active_) to_ = map;
}

void LineTool::release(render::MapView&, QPointF map) {
  if (!active_) return;
  active_ = false;
  sink_(edit::LineEdit{vec(from_), vec(map), settings_.radius, settings_.value});
}

void LineTool::paint(QPainter& p, const render::MapView&) const {
  if (!active_) return;
  p.setPen(brush_pen(settings_));
  p.drawLine(from_, to_);
}

void RowGapTool::press(render::MapView&, QPointF map, Qt::KeyboardModifiers) { polygon_ << map; }

void RowGapTool::move(render::MapView&, QPointF map, bool) { hover_ = map; }

void RowGapTool::release(render::MapView&, QPointF) {}

void RowGapTool::double_click(render::MapView&, QPointF) {
  // The double click's first press already added its corner, and the second press one more
  // at the same place: drop the duplicate.
  if (polygon_.size() >= 2 && polygon_.back() == polygon_[polygon_.size() - 2]) {
    polygon_.removeLast();
  }
  finish();
}

void RowGapTool::key(render::MapView&, int key) {
  if (key == Qt::Key_Return || key == Qt::Key_Enter) finish();
  if (key == Qt::Key_Escape) polygon_.clear();
  if (key == Qt::Key_Backspace && !polygon_.isEmpty()) polygon_.removeLast();
}

void RowGapTool::finish() {
  if (polygon_.size() < 3) return;
  edit::RowGapEdit e;
  for (const auto& p : polygon_) e.polygon.push_back(vec(p));
  e.max_gap = settings_.max_gap;
  e.direction = edit::row_direction(e.polygon);  // fixed now: later edits keep it
  polygon_.clear();
  sink_(std::move(e));
}

void RowGapTool::paint(QPainter& p, const render::MapView&) const {
  if (polygon_.isEmpty()) return;
  QPen pen(QColor(255, 220, 0), 2);
  pen.setCosmetic(true);
  p.setPen(pen);
  QColor fill(255, 220, 0, 50);
  p.setBrush(fill);
  QPolygonF shown = polygon_;
  shown << hover_;
  p.drawPolygon(shown);
}

}  // namespace agrimap::workbench
