#include "workbench/dataset_dock.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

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
  layout->addWidget(file_);
  layout->addWidget(streams_, 1);
  timeline_ = new Timeline;
  layout->addWidget(timeline_);
  setWidget(body);
}

void DatasetDock::set_dataset(const io::Dataset* dataset) {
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
    }
    item->setToolTip(0, tip);
  }
}

int DatasetDock::stream_rows() const { return streams_->topLevelItemCount(); }

}  // namespace agrimap::workbench
