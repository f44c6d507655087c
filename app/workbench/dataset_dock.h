// The Dataset dock: the opened file and its streams (name, type, message count, time span).
#pragma once

#include <QDockWidget>
#include <memory>

#include "io/dataset.h"

class QLabel;
class QTreeWidget;

namespace agrimap::workbench {

class DatasetDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit DatasetDock(QWidget* parent = nullptr);
  void set_dataset(const io::Dataset* dataset);  // nullptr: nothing open
  int stream_rows() const;                       // (tests)

 private:
  QLabel* file_;
  QTreeWidget* streams_;
};

}  // namespace agrimap::workbench
