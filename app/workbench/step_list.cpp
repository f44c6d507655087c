#include "workbench/step_list.h"
#include "workbench/plugin_text.h"

#include <QHeaderView>

namespace agrimap::workbench {

StepList::StepList(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(4);
  setHeaderLabels({tr("Step"), tr("Runs"), tr("Cache hits"), tr("Last [ms]")});
  setRootIsDecorated(false);
  setUniformRowHeights(true);
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < 4; ++c) header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  header()->setStretchLastSection(false);
}

void StepList::set_pipeline(const pipeline::PipelineDef* def) {
  clear();
  if (!def) return;
  for (const auto& step : def->steps) {
    auto* item = new QTreeWidgetItem(this);
    item->setText(0,
                  step.label.empty() ? QString::fromStdString(step.id) : plugin_text(step.label));
    item->setToolTip(0,
                     QString::fromStdString(step.id + (step.help.empty() ? "" : ": ") + step.help));
    item->setData(0, Qt::UserRole, QString::fromStdString(step.id));
    for (int c = 1; c < 4; ++c) item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
  }
}

void StepList::show_stats(const std::vector<pipeline::StepStats>& stats) {
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = topLevelItem(i);
    const QString id = item->data(0, Qt::UserRole).toString();
    for (const auto& st : stats) {
      if (QString::fromStdString(st.id) != id) continue;
      item->setText(1, QString::number(st.executions));
      item->setText(2, QString::number(st.cache_hits));
      item->setText(3, st.executions ? QString::number(st.last_ms, 'f', 1) : QString("–"));
      // Italic: the latest result came from the cache.
      QFont f = item->font(0);
      f.setItalic(st.last_was_hit);
      item->setFont(0, f);
    }
  }
}

}  // namespace agrimap::workbench
