#include "workbench/pipeline_dock.h"
#include "workbench/plugin_text.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

#include "run/pipeline_fit.h"
#include "workbench/param_panel.h"
#include "workbench/step_list.h"

namespace agrimap::workbench {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

PipelineDock::PipelineDock(const pipeline::PluginRegistry& registry, SessionWorker& worker,
                           QWidget* parent)
    : QDockWidget(tr("Pipeline"), parent), registry_(registry), worker_(worker) {
  setObjectName("pipeline_dock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  choice_ = new QComboBox;
  choice_->setObjectName("pipeline");
  // The methods first; the simulators (no input: they make a recording) after a separator.
  std::vector<std::shared_ptr<const pipeline::PipelineDef>> simulators;
  for (const auto& entry : registry_.plugins()) {
    for (const auto& def : entry.pipelines) {
      if (def->inputs.empty()) {
        simulators.push_back(def);
      } else {
        choice_->addItem(plugin_text(def->label), q(def->id));
      }
    }
  }
  if (!simulators.empty() && choice_->count() > 0) choice_->insertSeparator(choice_->count());
  for (const auto& def : simulators) {
    choice_->addItem(tr("%1 (simulator)").arg(plugin_text(def->label)), q(def->id));
  }
  preset_ = new QComboBox;
  preset_->setObjectName("preset");
  preset_->setToolTip(tr("A named parameter set for this pipeline; the fields it sets are bold"));
  description_ = new QLabel;
  description_->setWordWrap(true);
  panel_ = new ParamPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  // Editors shrink to the dock's width instead of scrolling sideways (spin boxes size
  // themselves for their widest value, e.g. "-1000000000.00 m").
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  auto* buttons = new QHBoxLayout;
  step_ = new QPushButton(tr("Step"));
  run_ = new QPushButton(tr("Run"));
  pause_ = new QPushButton(tr("Pause"));
  reset_ = new QPushButton(tr("Reset"));
  run_to_ = new QPushButton(tr("Run to cursor"));
  run_to_->setObjectName("run_to_cursor");
  run_to_->setToolTip(tr("Run the frames up to the timeline cursor"));
  step_->setToolTip(tr("Run one frame, or one batch step after the frames"));
  run_->setToolTip(tr("Run to the end in the background"));
  pause_->setToolTip(tr("Stop after the current frame"));
  reset_->setToolTip(tr("Back to the first frame; cached results are kept"));
  for (auto* b : {step_, run_, run_to_, pause_, reset_}) buttons->addWidget(b);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  status_ = new QLabel;
  status_->setWordWrap(true);
  steps_ = new StepList;

  // Parameters above, step list below, split so that neither clips the other.
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(scroll);
  split->addWidget(steps_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setChildrenCollapsible(false);
  split->setSizes({520, 150});  // [px] initial: parameters first, a few rows of steps
  layout->addWidget(choice_);
  layout->addWidget(preset_);
  layout->addWidget(description_);
  layout->addWidget(split, 1);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  setWidget(body);

  connect(choice_, &QComboBox::currentIndexChanged, this, &PipelineDock::on_pipeline_chosen);
  connect(choice_, &QComboBox::activated, this, [this] { chosen_ = true; });
  connect(preset_, &QComboBox::activated, this, &PipelineDock::on_preset_chosen);
  connect(panel_, &ParamPanel::edited, this, &PipelineDock::on_edited);
  connect(step_, &QPushButton::clicked, &worker_, &SessionWorker::step);
  connect(run_, &QPushButton::clicked, this, &PipelineDock::run);
  connect(pause_, &QPushButton::clicked, &worker_, &SessionWorker::pause);
  connect(run_to_, &QPushButton::clicked, this, [this] {
    if (cursor_) worker_.run_to(*cursor_);
  });
  connect(reset_, &QPushButton::clicked, &worker_, &SessionWorker::reset);
  connect(&worker_, &SessionWorker::opened, this, &PipelineDock::on_opened);
  connect(&worker_, &SessionWorker::param_checked, this, &PipelineDock::on_param_checked);
  connect(&worker_, &SessionWorker::progress, this, &PipelineDock::on_progress);
  connect(&worker_, &SessionWorker::stopped, this, &PipelineDock::on_stopped);
  connect(&worker_, &SessionWorker::busy_changed, this, &PipelineDock::update_buttons);
  on_pipeline_chosen();
}

void PipelineDock::set_dataset(std::shared_ptr<io::Dataset> dataset) {
  dataset_ = std::move(dataset);
  streams_.clear();                          // stream choices name another recording's streams
  if (dataset_ && offer_runnable()) return;  // another pipeline chosen: its session is open
  open_session();
}

bool PipelineDock::offer_runnable() {
  auto* model = qobject_cast<QStandardItemModel*>(choice_->model());
  std::vector<std::shared_ptr<const pipeline::PipelineDef>> defs;
  for (int i = 0; i < choice_->count(); ++i) {
    auto def = registry_.find_pipeline(choice_->itemData(i).toString().toStdString());
    if (!def) continue;  // the separator
    defs.push_back(def);
    const run::PipelineFit fit = run::pipeline_fit(*def, *dataset_);
    if (QStandardItem* item = model ? model->item(i) : nullptr) {
      item->setEnabled(fit.runnable || def->inputs.empty());  // simulators stay choosable
      item->setToolTip(fit.runnable ? plugin_text(def->description) : q(fit.reason));
    }
  }
  // A chosen pipeline (by the user, a project or --pipeline) stands while it can run.
  if (chosen_ && def_ && run::pipeline_fit(*def_, *dataset_).runnable) return false;
  const std::string best = run::best_pipeline(defs, *dataset_);
  const int index = choice_->findData(q(best));
  if (best.empty() || best == pipeline_id() || index < 0) return false;
  choice_->setCurrentIndex(index);  // on_pipeline_chosen opens the session
  return true;
}

bool PipelineDock::select_pipeline(const std::string& id) {
  const int index = choice_->findData(q(id));
  if (index < 0) return false;
  chosen_ = true;
  choice_->setCurrentIndex(index);  // emits on_pipeline_chosen when it changes
  return true;
}

bool PipelineDock::restore(const std::string& id, const std::map<std::string, std::string>& streams,
                           const pipeline::ParamValues& values, const std::string& preset) {
  if (!select_pipeline(id)) return false;
  streams_ = streams;
  values_ = values;
  preset_->setCurrentIndex(std::max(0, preset_->findData(q(preset))));
  panel_->set_values(values_);
  show_preset_marks();
  open_session();
  return true;
}

std::string PipelineDock::pipeline_id() const { return def_ ? def_->id : std::string(); }

std::vector<pipeline::Issue> PipelineDock::apply_overrides(
    const std::vector<std::string>& assignments) {
  if (!def_) return {{"", tr("no pipeline is selected").toStdString()}};
  pipeline::ParamValues next = values_;
  auto issues = def_->apply_overrides(assignments, next);
  if (issues.empty()) issues = def_->validate(next);
  if (!issues.empty()) return issues;
  if (next != values_) worker_.set_params(next);
  values_ = next;
  panel_->set_values(values_);
  return {};
}

void PipelineDock::run() { worker_.run(); }

void PipelineDock::edit_param(const std::string& key, const pipeline::ParamValue& value) {
  pipeline::ParamValues shown = values_;
  shown[key] = value;
  panel_->set_values(shown);
  on_edited(key, value);
}

void PipelineDock::set_cursor(std::optional<double> stamp) {
  cursor_ = stamp;
  update_buttons();
}

void PipelineDock::on_pipeline_chosen() {
  def_ = registry_.find_pipeline(choice_->currentData().toString().toStdString());
  values_ = def_ ? def_->defaults() : pipeline::ParamValues{};
  streams_.clear();  // stream choices name another pipeline's inputs
  description_->setText(def_ ? plugin_text(def_->description)
                             : tr("No pipeline plugins were found."));
  panel_->build(def_.get());
  fill_presets();
  steps_->set_pipeline(def_.get());
  open_session();
}

void PipelineDock::fill_presets() {
  preset_->clear();
  preset_->addItem(tr("No preset"), QString());
  if (def_) {
    for (const auto* p : registry_.presets(def_->id)) {
      preset_->addItem(p->user ? tr("%1 (yours)").arg(q(p->name)) : q(p->name), q(p->name));
      preset_->setItemData(preset_->count() - 1,
                           p->user ? q(p->description) : plugin_text(p->description),
                           Qt::ToolTipRole);
    }
  }
  preset_->setEnabled(preset_->count() > 1);
}

const pipeline::Preset* PipelineDock::preset() const {
  const std::string name = preset_->currentData().toString().toStdString();
  return def_ && !name.empty() ? registry_.find_preset(def_->id, name) : nullptr;
}

bool PipelineDock::select_preset(const std::string& name) {
  const int index = preset_->findData(q(name));
  if (index < 0) return false;
  preset_->setCurrentIndex(index);
  on_preset_chosen();
  return true;
}

void PipelineDock::on_preset_chosen() {
  if (!def_) return;
  const pipeline::Preset* p = preset();
  const pipeline::ParamValues next =
      p ? pipeline::with_preset(def_->defaults(), *p) : def_->defaults();
  if (next != values_) worker_.set_params(next);
  values_ = next;
  panel_->set_values(values_);
  show_preset_marks();
}

void PipelineDock::show_preset_marks() {
  const pipeline::Preset* p = preset();
  std::set<std::string> keys;
  if (p) {
    for (const auto& [key, value] : p->values) keys.insert(key);
  }
  panel_->mark_preset(keys, p ? q(p->name) : QString());
}

void PipelineDock::open_session() {
  ready_ = false;
  progress_->setValue(0);
  // Pipelines without inputs (simulators) run on one empty frame and need no file.
  if (def_ && (dataset_ || def_->inputs.empty())) {
    status_->setText(tr("Preparing the session…"));
    worker_.open(def_, dataset_, streams_, values_);
  } else {
    worker_.close();
    status_->setText(dataset_ ? QString() : tr("Open a file to run a pipeline."));
  }
  update_buttons();
}

void PipelineDock::on_opened(const QString& error) {
  ready_ = error.isEmpty();
  status_->setText(ready_ ? tr("Ready.") : tr("Cannot run on this file: %1").arg(error));
  update_buttons();
}

void PipelineDock::on_edited(const std::string& key, const pipeline::ParamValue& value) {
  // A running session stops after its current frame, then takes the new value and re-runs.
  if (worker_.busy()) worker_.pause();
  worker_.set_param(key, value);
}

void PipelineDock::on_param_checked(const ParamResult& result) {
  panel_->show_issues(result.key, result.issues);
  if (result.issues.empty()) values_ = result.values;
}

void PipelineDock::on_progress(const SessionSnapshot& s) {
  progress_->setValue(static_cast<int>(s.fraction * 1000));
  status_->setText(q(s.what));
  steps_->show_stats(s.stats);
}

void PipelineDock::on_stopped(const SessionSnapshot& s, const SessionResult& r) {
  steps_->show_stats(s.stats);
  const QString where = tr("frames %1/%2, batch steps %3/%4")
                            .arg(s.frames_done)
                            .arg(s.frames_total)
                            .arg(s.batch_done)
                            .arg(s.batch_total);
  progress_->setValue(s.finished ? 1000 : static_cast<int>(s.fraction * 1000));
  switch (r.state) {
    case pipeline::RunState::kFailed:
      status_->setText(tr("Failed: %1").arg(q(r.error)));
      break;
    case pipeline::RunState::kPaused:
      status_->setText(tr("Paused at %1.").arg(where));
      break;
    case pipeline::RunState::kCancelled:
      status_->setText(tr("Cancelled."));
      break;
    case pipeline::RunState::kDone:
      status_->setText(tr("Done: %1.").arg(where));
      break;
    case pipeline::RunState::kIdle:
      status_->setText(tr("Ready: %1.").arg(where));
      break;
  }
}

void PipelineDock::update_buttons() {
  const bool busy = worker_.busy();
  step_->setEnabled(ready_ && !busy);
  run_->setEnabled(ready_ && !busy);
  reset_->setEnabled(ready_ && !busy);
  run_to_->setEnabled(ready_ && !busy && cursor_.has_value());
  pause_->setEnabled(busy);
}

}  // namespace agrimap::workbench
