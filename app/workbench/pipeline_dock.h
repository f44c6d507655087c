// The Pipeline dock and its controller: pipeline choice, generated parameter panel,
// Step / Run / Pause / Reset, progress and the step list. The session itself runs on the
// SessionWorker's thread; this class only sends commands and shows what comes back.
#pragma once

#include <QDockWidget>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "pipeline/registry.h"
#include "workbench/session_worker.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace agrimap::workbench {

class ParamPanel;
class StepList;

class PipelineDock : public QDockWidget {
  Q_OBJECT

 public:
  PipelineDock(const pipeline::PluginRegistry& registry, SessionWorker& worker,
               QWidget* parent = nullptr);

  // The dataset sessions run on (nullptr: none); opens a new session when a pipeline is set.
  void set_dataset(std::shared_ptr<io::Dataset> dataset);
  // Chooses a pipeline by id; false when the registry has no such pipeline.
  bool select_pipeline(const std::string& id);
  std::string pipeline_id() const;
  // A project's pipeline, stream choices (pipeline input -> dataset stream) and complete
  // parameter values (run::resolve_params), set at once and opened in one session. False when
  // the registry has no such pipeline.
  bool restore(const std::string& id, const std::map<std::string, std::string>& streams,
               const pipeline::ParamValues& values, const std::string& preset = {});
  // Chooses a preset of the current pipeline by name ("" for none): the parameters go to the
  // defaults with the preset applied, and the fields it sets are marked. False when the
  // pipeline has no such preset.
  bool select_preset(const std::string& name);
  // The chosen preset, or null.
  const pipeline::Preset* preset() const;
  const std::map<std::string, std::string>& streams() const { return streams_; }
  // `key=value` overrides as the CLI takes them (--set); applied only when all are valid.
  std::vector<pipeline::Issue> apply_overrides(const std::vector<std::string>& assignments);
  const pipeline::ParamValues& values() const { return values_; }
  ParamPanel* panel() const { return panel_; }
  void run();  // the Run button
  // An edit from outside the panel (the ROI box in the 3D view): shown in the panel and
  // applied as if typed there (validated, then the affected steps re-run).
  void edit_param(const std::string& key, const pipeline::ParamValue& value);
  // The timeline cursor [s] that "Run to cursor" runs to (nullopt: no timeline).
  void set_cursor(std::optional<double> stamp);
  bool session_ready() const { return ready_; }

 private:
  // Greys the pipelines that cannot run on dataset_ (the reason as tooltip) and, unless a
  // pipeline that can run was chosen (by the user, a project or --pipeline), selects the best
  // fit. True when it changed the pipeline.
  bool offer_runnable();
  void on_pipeline_chosen();
  void on_preset_chosen();
  void fill_presets();
  void show_preset_marks();
  void open_session();
  void on_opened(const QString& error);
  void on_edited(const std::string& key, const pipeline::ParamValue& value);
  void on_param_checked(const ParamResult& result);
  void on_progress(const SessionSnapshot& s);
  void on_stopped(const SessionSnapshot& s, const SessionResult& r);
  void update_buttons();

  const pipeline::PluginRegistry& registry_;
  SessionWorker& worker_;
  std::shared_ptr<io::Dataset> dataset_;
  std::shared_ptr<const pipeline::PipelineDef> def_;
  pipeline::ParamValues values_;
  std::map<std::string, std::string> streams_;  // a project's choices; empty: first of each type
  bool ready_ = false;                          // the worker holds a session for def_ on dataset_
  bool chosen_ = false;                         // a pipeline was chosen, not preselected

  QComboBox* choice_;
  QComboBox* preset_;  // "no preset", then the pipeline's presets
  QLabel* description_;
  ParamPanel* panel_;
  QPushButton *step_, *run_, *pause_, *reset_, *run_to_;
  std::optional<double> cursor_;  // [s]
  QProgressBar* progress_;
  QLabel* status_;
  StepList* steps_;
};

}  // namespace agrimap::workbench
