#include "workbench/dataset_dock.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "workbench/imu_plot.h"
#include "workbench/timeline.h"

namespace agrimap::workbench {

DatasetDock::DatasetDock(QWidget* parent) : QDockWidget(tr("Dataset"), parent) {
  setObjectName("dataset_dock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  file_ = new QLabel(tr("No file open. Use File > Open or drop a file on the window."));
  file_->setWordWrap(true);
  streams_ = new QTreeWidget;
  streams_->setColumnCount(3);
  streams_->setHeaderLabels({tr("Stream"), tr("Type"), tr("Count")});
  streams_->setRootIsDecorated(false);
  streams_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  streams_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  streams_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  streams_->header()->setStretchLastSection(false);
  streams_->setToolTip(tr("Tick a stream (or click it) to show it in the 3D view"));
  connect(streams_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (column != 0) return;
    ticked_ = true;
    emit stream_toggled(item->text(0), item->checkState(0) == Qt::Checked);
  });
  connect(streams_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    if (!ticked_ && (item->flags() & Qt::ItemIsUserCheckable)) {
      item->setCheckState(0, item->checkState(0) == Qt::Checked ? Qt::Unchecked : Qt::Checked);
    }
    ticked_ = false;
  });
  layout->addWidget(file_);
  layout->addWidget(streams_, 1);
  imu_plot_ = new ImuPlot;
  layout->addWidget(imu_plot_);
  timeline_ = new Timeline;
  layout->addWidget(timeline_);
  setWidget(body);
}

void DatasetDock::set_dataset(const io::Dataset* dataset) {
  QSignalBlocker quiet(streams_);
  streams_->clear();
  if (!dataset) {
    file_->setText(tr("No file open."));
    return;
  }
  const QString path = QString::fromStdString(dataset->path());
  file_->setText(
      tr("%1 (%2)").arg(QFileInfo(path).fileName(), QString::fromStdString(dataset->format())));
  file_->setToolTip(path);
  for (const auto& s : dataset->streams()) {
    auto* item = new QTreeWidgetItem(streams_);
    item->setText(0, QString::fromStdString(s.name));
    item->setText(1, QString::fromStdString(s.type));
    item->setText(2, QString::number(s.count));
    item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    QString tip = tr("%1 messages, %2 s to %3 s")
                      .arg(s.count)
                      .arg(s.first_stamp, 0, 'f', 3)
                      .arg(s.last_stamp, 0, 'f', 3);
    if (!s.readable) {
      tip += "\n" + tr("Listed only: agrimap has no decoder for this type.");
      item->setForeground(0, QColor(128, 128, 128));
    } else {
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(0, Qt::Unchecked);
    }
    item->setToolTip(0, tip);
  }
}

int DatasetDock::stream_rows() const { return streams_->topLevelItemCount(); }

QTreeWidgetItem* DatasetDock::row(const QString& name) const {
  for (int i = 0; i < streams_->topLevelItemCount(); ++i) {
    if (streams_->topLevelItem(i)->text(0) == name) return streams_->topLevelItem(i);
  }
  return nullptr;
}

void DatasetDock::set_stream_shown(const QString& name, bool shown) {
  if (QTreeWidgetItem* item = row(name))
    item->setCheckState(0, shown ? Qt::Checked : Qt::Unchecked);
  ticked_ = false;
}

bool DatasetDock::stream_shown(const QString& name) const {
  const QTreeWidgetItem* item = row(name);
  return item && item->checkState(0) == Qt::Checked;
}

}  // namespace agrimap::workbench
