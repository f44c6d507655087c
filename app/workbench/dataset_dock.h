// The Dataset dock: the opened file, its streams (name, type, message count, time span) and
// the timeline over the frames.
#pragma once

#include <QDockWidget>
#include <memory>

#include "io/dataset.h"

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace agrimap::workbench {

class ImuPlot;
class Timeline;

class DatasetDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit DatasetDock(QWidget* parent = nullptr);
  void set_dataset(const io::Dataset* dataset);  // nullptr: nothing open
  int stream_rows() const;                       // (tests)
  Timeline* timeline() const { return timeline_; }
  ImuPlot* imu_plot() const { return imu_plot_; }
  // Ticks or unticks stream `name` (emits stream_toggled when that changes it).
  void set_stream_shown(const QString& name, bool shown);
  bool stream_shown(const QString& name) const;

 signals:
  // The user ticked (or clicked) a stream to show it in the view, or unticked it.
  void stream_toggled(const QString& name, bool shown);

 private:
  QLabel* file_;
  QTreeWidgetItem* row(const QString& name) const;
  QTreeWidget* streams_;
  Timeline* timeline_;
  ImuPlot* imu_plot_;
  bool ticked_ = false;  // the click that follows a tick must not untick it again
};

}  // namespace agrimap::workbench
