#include "workbench/status_panel.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>

#include "model/cloud.h"
#include "model/laser_scan.h"

namespace agrimap::workbench {
namespace {

// The user's locale (its decimal separator) without digit grouping: a GPS-week stamp or a
// UTM easting reads 1282836406.79, not 1,282,836,406.79.
QString plain_number(double v, int decimals) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(v, 'f', decimals);
}

}  // namespace

std::optional<double> latest_stamp(const pipeline::ProductMap& products) {
  std::optional<double> t;
  for (const auto& [name, p] : products) {
    std::optional<double> s;
    if (const auto* c = p.get<PointCloudFrame>()) s = c->stamp;
    if (const auto* l = p.get<LaserScan>()) s = l->stamp;
    if (s && (!t || *s > *t)) t = s;
  }
  return t;
}

StatusPanel::StatusPanel(QStatusBar* bar) : QObject(bar) {
  frame_ = new QLabel;
  time_ = new QLabel;
  cursor_ = new QLabel;
  frame_->setObjectName("status_frame");
  time_->setObjectName("status_time");
  cursor_->setObjectName("status_cursor");
  for (QLabel* l : {frame_, time_, cursor_}) {
    l->setMinimumWidth(120);
    bar->addPermanentWidget(l);
  }
  clear();
}

void StatusPanel::show_snapshot(const SessionSnapshot& s, double start) {
  frame_->setText(tr("frame %1/%2").arg(s.frames_done).arg(s.frames_total));
  if (const auto t = latest_stamp(s.products)) {
    time_->setText(tr("t = %1 s").arg(plain_number(*t - start, 2)));
  }
}

void StatusPanel::show_cursor(QPointF map) {
  cursor_->setText(tr("x %1 m, y %2 m").arg(plain_number(map.x(), 2), plain_number(map.y(), 2)));
}

void StatusPanel::clear_cursor() { cursor_->setText(tr("x –, y –")); }

void StatusPanel::clear() {
  frame_->setText(tr("frame –"));
  time_->setText(tr("t = –"));
  clear_cursor();
}

QString StatusPanel::frame_text() const { return frame_->text(); }
QString StatusPanel::time_text() const { return time_->text(); }
QString StatusPanel::cursor_text() const { return cursor_->text(); }

}  // namespace agrimap::workbench
