#include "render/map_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace agrimap::render {
namespace {

// ROS map_server's colours: free 254, occupied 0, unknown 205; in between a grey ramp.
QRgb cell_colour(std::int8_t v) {
  if (v < 0) return qRgb(205, 205, 205);
  const int g = 254 - (v * 254) / 100;
  return qRgb(g, g, g);
}

}  // namespace

QPolygonF grid_outline(const GridGeometry& g) {
  const double c = std::cos(g.origin.yaw), s = std::sin(g.origin.yaw);
  const double w = g.width * g.resolution, h = g.height * g.resolution;
  QPolygonF out;
  for (const auto& [gx, gy] : {std::pair{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}}) {
    out << QPointF(g.origin.x + c * gx - s * gy, g.origin.y + s * gx + c * gy);
  }
  return out;
}

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
  setAutoFillBackground(false);
}

void MapView::set_grid(std::shared_ptr<const OccupancyGrid> grid, bool fit_view) {
  grid_ = std::move(grid);
  rebuild_image();
  if (fit_view || !fitted_) fit();
  update();
}

void MapView::rebuild_image() {
  image_ = QImage();
  if (!grid_ || grid_->width() <= 0 || grid_->height() <= 0 || !grid_->valid()) return;
  image_ = QImage(grid_->width(), grid_->height(), QImage::Format_RGB32);
  for (int y = 0; y < grid_->height(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(image_.scanLine(y));
    for (int x = 0; x < grid_->width(); ++x) line[x] = cell_colour(grid_->at(x, y));
  }
}

void MapView::set_trajectory(std::vector<QPointF> points_map) {
  trajectory_ = std::move(points_map);
  if (!fitted_) fit();
  update();
}

void MapView::set_outlines(std::vector<QPolygonF> outlines_map) {
  outlines_ = std::move(outlines_map);
  update();
}

void MapView::set_overlay_points(std::vector<QPointF> points_map, QColor colour) {
  ghost_ = std::move(points_map);
  ghost_colour_ = colour;
  if (!grid_ && trajectory_.size() < 2 && !navigated_) fit();  // nothing else to frame
  update();
}

void MapView::set_tool(MapTool* tool) {
  tool_ = tool;
  tool_drag_ = false;
  setCursor(tool ? Qt::CrossCursor : Qt::OpenHandCursor);
  update();
}

void MapView::fit() {
  QRectF box;
  if (grid_ && !image_.isNull()) {
    box = grid_outline(grid_->geometry).boundingRect();
  } else if (trajectory_.size() > 1) {
    box = QPolygonF(QVector<QPointF>(trajectory_.begin(), trajectory_.end())).boundingRect();
  } else if (ghost_.size() > 1) {  // a scan before any map
    box = QPolygonF(QVector<QPointF>(ghost_.begin(), ghost_.end())).boundingRect();
  }
  if (box.isEmpty() || width() <= 0 || height() <= 0) return;
  fitted_ = true;
  navigated_ = false;
  centre_ = box.center();
  scale_ = 0.95 * std::min(width() / box.width(), height() / box.height());
  update();
}

QTransform MapView::map_to_widget() const {
  QTransform t;
  t.translate(width() / 2.0, height() / 2.0);
  t.scale(scale_, -scale_);
  t.translate(-centre_.x(), -centre_.y());
  return t;
}

QPointF MapView::to_map(QPointF widget) const { return map_to_widget().inverted().map(widget); }
QPointF MapView::to_widget(QPointF map) const { return map_to_widget().map(map); }

void MapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(60, 63, 68));
  p.setTransform(map_to_widget());
  if (grid_ && !image_.isNull()) {
    // Cell (0, 0) at the grid origin, x along the origin's heading, one cell = resolution.
    const auto& g = grid_->geometry;
    p.save();
    p.translate(g.origin.x, g.origin.y);
    p.rotate(g.origin.yaw * 180.0 / M_PI);
    p.scale(g.resolution, g.resolution);
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p.drawImage(QPointF(0, 0), image_);
    p.restore();
  }
  p.setRenderHint(QPainter::Antialiasing, true);
  QPen outline(QColor(80, 160, 255), 0);  // cosmetic: 1 px whatever the zoom
  outline.setCosmetic(true);
  p.setPen(outline);
  p.setBrush(Qt::NoBrush);
  for (const auto& o : outlines_) p.drawPolygon(o);
  if (trajectory_.size() > 1) {
    QPen path(QColor(230, 60, 60), 2);
    path.setCosmetic(true);
    p.setPen(path);
    p.drawPolyline(trajectory_.data(), static_cast<int>(trajectory_.size()));
  }
  if (overlay_) overlay_(p, *this);
  if (!ghost_.empty()) {
    // In widget pixels, so a dot stays 4 px at any zoom; a dark rim keeps it visible on
    // free (white), occupied (black) and unknown (grey) cells alike.
    p.save();
    p.resetTransform();
    p.setRenderHint(QPainter::Antialiasing, false);
    const QTransform t = map_to_widget();
    QPen rim(QColor(20, 20, 20), 1);
    p.setPen(rim);
    p.setBrush(ghost_colour_);
    for (const QPointF& m : ghost_) {
      const QPointF w = t.map(m);
      if (rect().contains(w.toPoint())) p.drawRect(QRectF(w.x() - 2, w.y() - 2, 4, 4));
    }
    p.restore();
  }
  if (tool_) tool_->paint(p, *this);
}

void MapView::set_overlay(std::function<void(QPainter&, const MapView&)> overlay) {
  overlay_ = std::move(overlay);
  update();
}

void MapView::mousePressEvent(QMouseEvent* e) {
  setFocus();
  if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && !tool_)) {
    pan_from_ = e->position().toPoint();
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (e->button() == Qt::LeftButton && tool_) {
    tool_drag_ = true;
    tool_->press(*this, to_map(e->position()), e->modifiers());
    update();
  }
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
  cursor_ = to_map(e->position());
  emit cursor_moved(*cursor_);
  if (pan_from_) {
    const QPointF d = e->position() - QPointF(*pan_from_);
    centre_ -= QPointF(d.x() / scale_, -d.y() / scale_);
    navigated_ = true;
    pan_from_ = e->position().toPoint();
    update();
    return;
  }
  if (tool_) {
    tool_->move(*this, *cursor_, tool_drag_);
    update();
  }
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
  if (pan_from_ && (e->button() == Qt::MiddleButton || e->button() == Qt::LeftButton)) {
    pan_from_.reset();
    setCursor(tool_ ? Qt::CrossCursor : Qt::OpenHandCursor);
    return;
  }
  if (e->button() == Qt::LeftButton && tool_ && tool_drag_) {
    tool_drag_ = false;
    tool_->release(*this, to_map(e->position()));
    update();
  }
}

void MapView::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && tool_) {
    tool_->double_click(*this, to_map(e->position()));
    update();
  }
}

void MapView::wheelEvent(QWheelEvent* e) {
  const QPointF anchor = to_map(e->position());
  const double factor = std::pow(1.0015, e->angleDelta().y());
  scale_ = std::clamp(scale_ * factor, 1e-3, 1e5);
  navigated_ = true;
  // Keep the map point under the cursor where it was.
  const QPointF moved = to_map(e->position());
  centre_ += anchor - moved;
  update();
}

void MapView::keyPressEvent(QKeyEvent* e) {
  if (tool_) {
    tool_->key(*this, e->key());
    update();
  }
  QWidget::keyPressEvent(e);
}

void MapView::leaveEvent(QEvent*) {
  cursor_.reset();
  emit cursor_left();
}

void MapView::resizeEvent(QResizeEvent*) {
  // A map fitted while its tab was hidden was fitted to the wrong size: fit it again on the
  // first real size, and on every resize until the user pans or zooms.
  if (!fitted_ || !navigated_) fit();
}

}  // namespace agrimap::render
