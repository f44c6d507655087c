// The Pipeline dock's step list: per step, its real runs, cache hits and last run time, from
// Session::stats().
#pragma once

#include <QTreeWidget>
#include <vector>

#include "pipeline/pipeline.h"
#include "pipeline/session.h"

namespace agrimap::workbench {

class StepList : public QTreeWidget {
  Q_OBJECT

 public:
  explicit StepList(QWidget* parent = nullptr);
  void set_pipeline(const pipeline::PipelineDef* def);  // one row per step, zeroed
  void show_stats(const std::vector<pipeline::StepStats>& stats);
};

}  // namespace agrimap::workbench
