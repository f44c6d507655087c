#include "workbench/imu_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace agrimap::workbench {
namespace {

// One curve of `v` over `t` into `box`, scaled to the curve's own 1st..99th percentile.
void curve(QPainter& p, const QRectF& box, const std::vector<double>& t, double t0, double t1,
           const std::vector<double>& v, QColor colour, const QString& label, int row) {
  if (v.empty() || !(t1 > t0)) return;
  std::vector<double> sorted(v);
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[sorted.size() / 100], hi = sorted[sorted.size() * 99 / 100];
  const double span = hi > lo ? hi - lo : 1.0;
  QPainterPath path;
  // At most one vertex per pixel column: 12k IMU samples on 300 px need no more.
  const std::size_t step = std::max<std::size_t>(1, v.size() / std::max(1, int(box.width())));
  for (std::size_t i = 0; i < v.size(); i += step) {
    const double x = box.left() + (t[i] - t0) / (t1 - t0) * box.width();
    const double y = box.bottom() - std::clamp((v[i] - lo) / span, 0.0, 1.0) * box.height();
    if (i == 0) {
      path.moveTo(x, y);
    } else {
      path.lineTo(x, y);
    }
  }
  p.setPen(QPen(colour, 1));
  p.drawPath(path);
  p.drawText(QPointF(box.left() + 4, box.top() + 12 + 12 * row),
             QString("%1  %2 .. %3").arg(label).arg(lo, 0, 'f', 2).arg(hi, 0, 'f', 2));
}

}  // namespace

ImuPlot::ImuPlot(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(90);
  setVisible(false);
}

void ImuPlot::set_series(const QString& stream, ImuSeries series) {
  if (series.t.empty()) {
    series_.erase(stream);
  } else {
    series_[stream] = std::move(series);
  }
  setVisible(!series_.empty());
  update();
}

void ImuPlot::set_cursor(double stamp) {
  cursor_ = stamp;
  if (isVisible()) update();
}

void ImuPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(30, 32, 36));
  if (series_.empty()) return;
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * 0.85);
  p.setFont(f);
  double t0 = INFINITY, t1 = -INFINITY;
  for (const auto& [name, s] : series_) {
    t0 = std::min(t0, s.t.front());
    t1 = std::max(t1, s.t.back());
  }
  const QRectF box = QRectF(rect()).adjusted(2, 2, -2, -2);
  int row = 0;
  for (const auto& [name, s] : series_) {
    curve(p, box, s.t, t0, t1, s.yaw_rate, QColor(90, 200, 255), name + tr(" yaw rate [deg/s]"),
          row++);
    curve(p, box, s.t, t0, t1, s.accel, QColor(255, 170, 60), name + tr(" |acc| [m/s²]"), row++);
  }
  if (t1 > t0 && cursor_ >= t0 && cursor_ <= t1) {
    const double x = box.left() + (cursor_ - t0) / (t1 - t0) * box.width();
    p.setPen(QPen(QColor(240, 240, 240), 1, Qt::DashLine));
    p.drawLine(QPointF(x, box.top()), QPointF(x, box.bottom()));
  }
}

}  // namespace agrimap::workbench
