// The Sweep dock: an `agrimap-cli sweep` table (DIR/sweep.csv, one row per cell) beside the
// map of the selected cell (DIR/cells/<cell>/map.pgm). Opened from File > Open sweep table.
#pragma once

#include <QDockWidget>
#include <QStringList>

#include "model/expected.h"

class QLabel;
class QMainWindow;
class QTableWidget;

namespace agrimap::workbench {

class SweepDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit SweepDock(QWidget* parent = nullptr);
  // Adds a hidden Sweep dock and File > Open sweep table... to `window` (after its menus).
  static SweepDock* install(QMainWindow* window);

  // Reads sweep.csv into the table (numbers sort as numbers) and shows the dock; errors name
  // the file.
  Status open(const QString& csv_path);
  int rows() const;
  QStringList headers() const;
  void select_row(int row);
  // The map file shown for the selected cell, "" when none is.
  QString shown_map() const { return shown_map_; }

 signals:
  void cell_selected(const QString& cell_dir);

 private:
  void show_cell(int row);

  QTableWidget* table_;
  QLabel* map_;
  QString dir_;  // the sweep's folder
  QString shown_map_;
};

}  // namespace agrimap::workbench
