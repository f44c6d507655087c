// The Dataset dock: the opened file, its streams (name, type, message count, time span) and
// the timeline over the frames.
#pragma once

#include <QDockWidget>
#include <memory>

#include "io/dataset.h"

class QLabel;
class QTreeWidget;

namespace agrimap::workbench {

class Timeline;

class DatasetDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit DatasetDock(QWidget* parent = nullptr);
  void set_dataset(const io::Dataset* dataset);  // nullptr: nothing open
  int stream_rows() const;                       // (tests)
  Timeline* timeline() const { return timeline_; }

 private:
  QLabel* file_;
  QTreeWidget* streams_;
  Timeline* timeline_;
};

}  // namespace agrimap::workbench
