#include "sweep_dock.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QSplitter>
#include <QTableWidget>
#include <QTextStream>

namespace agrimap::workbench {
namespace {

// One CSV line into fields ("" quotes a field holding commas or quotes).
QStringList csv_fields(const QString& line) {
  QStringList out;
  QString field;
  bool quoted = false;
  for (int i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      field += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out << field;
      field.clear();
    } else {
      field += c;
    }
  }
  out << field;
  return out;
}

}  // namespace

SweepDock::SweepDock(QWidget* parent) : QDockWidget(tr("Sweep"), parent) {
  setObjectName("sweep_dock");
  auto* split = new QSplitter(Qt::Horizontal, this);
  table_ = new QTableWidget(split);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  map_ = new QLabel(tr("Select a cell to see its map"), split);
  map_->setAlignment(Qt::AlignCenter);
  map_->setMinimumSize(200, 200);
  split->addWidget(table_);
  split->addWidget(map_);
  setWidget(split);
  connect(table_, &QTableWidget::currentCellChanged, this,
          [this](int row, int, int, int) { show_cell(row); });
}

SweepDock* SweepDock::install(QMainWindow* window) {
  auto* dock = new SweepDock(window);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock);
  dock->hide();
  const auto menus = window->menuBar()->actions();
  if (!menus.isEmpty() && menus.first()->menu()) {
    menus.first()->menu()->addAction(tr("Open s&weep table..."), dock, [dock, window] {
      const QString csv = QFileDialog::getOpenFileName(window, tr("Open sweep table"), {},
                                                       tr("Sweep tables (sweep.csv *.csv)"));
      if (!csv.isEmpty()) (void)dock->open(csv);
    });
  }
  return dock;
}

Status SweepDock::open(const QString& csv_path) {
  QFile f(csv_path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return Error{csv_path.toStdString() + ": cannot be read"};
  }
  QTextStream in(&f);
  const QStringList header = csv_fields(in.readLine());
  if (header.size() < 3 || header[0] != "cell") {
    return Error{csv_path.toStdString() + ": not a sweep table (no 'cell' column)"};
  }
  table_->setSortingEnabled(false);
  table_->clear();
  table_->setColumnCount(header.size());
  table_->setHorizontalHeaderLabels(header);
  table_->setRowCount(0);
  while (!in.atEnd()) {
    const QStringList fields = csv_fields(in.readLine());
    const int row = table_->rowCount();
    table_->insertRow(row);
    for (int c = 0; c < fields.size() && c < header.size(); ++c) {
      auto* item = new QTableWidgetItem;
      bool number = false;
      const double v = fields[c].toDouble(&number);
      if (number && c > 0) {
        item->setData(Qt::DisplayRole, v);
      } else {
        item->setText(fields[c]);
      }
      table_->setItem(row, c, item);
    }
  }
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->resizeSections(QHeaderView::ResizeToContents);
  dir_ = QFileInfo(csv_path).absolutePath();
  shown_map_.clear();
  map_->setText(tr("Select a cell to see its map"));
  show();
  raise();
  return {};
}

int SweepDock::rows() const { return table_->rowCount(); }

QStringList SweepDock::headers() const {
  QStringList out;
  for (int c = 0; c < table_->columnCount(); ++c) out << table_->horizontalHeaderItem(c)->text();
  return out;
}

void SweepDock::select_row(int row) { table_->setCurrentCell(row, 0); }

void SweepDock::show_cell(int row) {
  shown_map_.clear();
  if (row < 0 || !table_->item(row, 0)) return;
  const QString cell = dir_ + "/cells/" + table_->item(row, 0)->text();
  const QString pgm = cell + "/map.pgm";
  QImage image(pgm);
  if (image.isNull()) {
    map_->setText(tr("No map in %1").arg(cell));
  } else {
    map_->setPixmap(QPixmap::fromImage(image).scaled(map_->size(), Qt::KeepAspectRatio));
    shown_map_ = pgm;
  }
  emit cell_selected(cell);
}

}  // namespace agrimap::workbench
