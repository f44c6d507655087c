// The status bar's permanent fields: the session's frame, the time of the latest frame and
// the map coordinates under the cursor in the 2D view.
#pragma once

#include <QObject>
#include <QPointF>
#include <optional>

#include "pipeline/product.h"
#include "workbench/session_snapshot.h"

class QLabel;
class QStatusBar;

namespace agrimap::workbench {

// The newest sensor stamp among the products (clouds, scans) [s], if any has one.
std::optional<double> latest_stamp(const pipeline::ProductMap& products);

class StatusPanel : public QObject {
  Q_OBJECT

 public:
  explicit StatusPanel(QStatusBar* bar);
  // `start` [s]: the recording's first stamp; the time shown is seconds since it.
  void show_snapshot(const SessionSnapshot& s, double start);
  void show_cursor(QPointF map);  // [m]
  void clear_cursor();
  void clear();
  QString frame_text() const;
  QString time_text() const;
  QString cursor_text() const;

 private:
  QLabel *frame_, *time_, *cursor_;
};

}  // namespace agrimap::workbench
