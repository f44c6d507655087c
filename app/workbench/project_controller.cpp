#include "workbench/project_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

#include "run/run_spec.h"
#include "workbench/log_dock.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"

namespace agrimap::workbench {

namespace {
constexpr int kRecentMax = 8;
const char* kRecentKey = "recent_projects";
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

ProjectController::ProjectController(MainWindow& window, MapEditor& editor)
    : QObject(&window), window_(window), editor_(editor) {
  connect(&editor_, &MapEditor::edits_changed, this, &ProjectController::changed);
  mark_clean();
}

void ProjectController::add_actions(QMenu* menu, QAction* before) {
  auto* fresh = new QAction(tr("&New project"), menu);
  fresh->setShortcut(QKeySequence::New);
  connect(fresh, &QAction::triggered, this, [this] {
    if (confirm_discard()) new_project();
  });
  auto* open = new QAction(tr("Open &project…"), menu);
  open->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(open, &QAction::triggered, this, [this] {
    if (confirm_discard()) choose_and_open();
  });
  auto* recent = new QMenu(tr("Open &recent"), menu);
  connect(recent, &QMenu::aboutToShow, this, [this, recent] { fill_recent(recent); });
  auto* save = new QAction(tr("&Save project"), menu);
  save->setShortcut(QKeySequence::Save);
  connect(save, &QAction::triggered, this, [this] { (void)save_current(); });
  auto* save_as_action = new QAction(tr("Save project &as…"), menu);
  save_as_action->setShortcut(QKeySequence::SaveAs);
  connect(save_as_action, &QAction::triggered, this, [this] { (void)save_as(); });
  menu->insertActions(before, {fresh, open});
  menu->insertMenu(before, recent);
  menu->insertActions(before, {save, save_as_action});
  menu->insertSeparator(before);
}

void ProjectController::fill_recent(QMenu* menu) {
  menu->clear();
  const QStringList files = recent();
  if (files.isEmpty()) menu->addAction(tr("(none)"))->setEnabled(false);
  for (const QString& f : files) {
    menu->addAction(f, this, [this, f] {
      if (!confirm_discard()) return;
      if (Status s = open(f); !s.ok()) fail(tr("Cannot open the project"), s.error());
    });
  }
}

QStringList ProjectController::recent() const {
  return QSettings().value(kRecentKey).toStringList();
}

void ProjectController::remember(const QString& path) {
  QStringList files = recent();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kRecentMax) files.removeLast();
  QSettings().setValue(kRecentKey, files);
}

void ProjectController::choose_and_open() {
  const QString path =
      QFileDialog::getOpenFileName(&window_, tr("Open a project"), QString(),
                                   tr("agrimap projects (*.agrimap.json *.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (Status s = open(path); !s.ok()) fail(tr("Cannot open the project"), s.error());
}

Status ProjectController::open(const QString& path) {
  const auto lookup = [this](const std::string& id) {
    return window_.registry().find_pipeline(id);
  };
  auto spec = run::open_project(path.toStdString(), lookup,
                                [this](const std::string& id, const std::string& name) {
                                  return window_.registry().find_preset(id, name);
                                });
  if (!spec.ok()) return Error{spec.error()};
  auto values = run::resolve_params(*spec);
  if (!values.ok()) return Error{path.toStdString() + ": " + values.error()};
  if (Status s = window_.open_file(q(spec->input())); !s.ok()) return s;
  if (!window_.pipeline_dock()->restore(spec->pipeline->id, spec->streams, *values,
                                        spec->preset ? spec->preset->name : std::string())) {
    return Error{path.toStdString() + ": pipeline '" + spec->pipeline->id + "' is not installed"};
  }
  editor_.set_edits(spec->edits);
  loaded_ = std::move(*spec);
  path_ = path;
  remember(path);
  mark_clean();
  return {};
}

run::RunSpec ProjectController::current() const {
  run::RunSpec spec;
  const PipelineDock* dock = window_.pipeline_dock();
  spec.pipeline = window_.registry().find_pipeline(dock->pipeline_id());
  if (const pipeline::Preset* preset = dock->preset(); spec.pipeline && preset) {
    spec.preset = *preset;
    spec.values = dock->values();  // to_project keeps only what differs from the preset
  } else if (spec.pipeline) {
    const auto defaults = spec.pipeline->defaults();
    for (const auto& [key, value] : dock->values()) {
      auto d = defaults.find(key);
      if (d == defaults.end() || d->second != value) spec.values[key] = value;
    }
  }
  const std::string input = window_.dataset_path().toStdString();
  if (!input.empty()) spec.inputs.push_back({input, ""});
  if (loaded_.pipeline && spec.pipeline && loaded_.pipeline->id == spec.pipeline->id) {
    spec.streams = loaded_.streams;
    spec.exports = loaded_.exports;
  }
  spec.edits = editor_.edits();
  return spec;
}

std::string ProjectController::state_text() const {
  return pipeline::project_to_text(run::to_project(current(), ""));
}

bool ProjectController::dirty() const { return state_text() != clean_state_; }

void ProjectController::mark_clean() {
  clean_state_ = state_text();
  emit changed();
}

Status ProjectController::save(const QString& path) {
  run::RunSpec spec = current();
  if (Status s = run::save_project(spec, path.toStdString()); !s.ok()) return s;
  loaded_ = std::move(spec);
  path_ = path;
  remember(path);
  mark_clean();
  return {};
}

bool ProjectController::save_current() {
  if (path_.isEmpty()) return save_as();
  if (Status s = save(path_); !s.ok()) {
    fail(tr("Cannot save the project"), s.error());
    return false;
  }
  return true;
}

bool ProjectController::save_as() {
  QString path = QFileDialog::getSaveFileName(&window_, tr("Save the project"),
                                              path_.isEmpty() ? "project.agrimap.json" : path_,
                                              tr("agrimap projects (*.agrimap.json *.json)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".json")) path += ".agrimap.json";
  if (Status s = save(path); !s.ok()) {
    fail(tr("Cannot save the project"), s.error());
    return false;
  }
  return true;
}

void ProjectController::new_project() {
  window_.close_file();
  editor_.set_edits({});
  loaded_ = run::RunSpec{};
  path_.clear();
  mark_clean();
}

bool ProjectController::confirm_discard() {
  if (!dirty()) return true;
  QMessageBox::StandardButton answer;
  if (answer_) {
    answer = *answer_;
  } else {
    answer = QMessageBox::question(
        &window_, tr("Unsaved changes"), tr("The project has unsaved changes. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  }
  if (answer == QMessageBox::Save) return save_current();
  return answer == QMessageBox::Discard;
}

void ProjectController::fail(const QString& title, const std::string& error) {
  window_.log_dock()->append(static_cast<int>(pipeline::LogLevel::kError), "project", q(error));
  if (window_.error_dialogs()) QMessageBox::warning(&window_, title, q(error));
}

}  // namespace agrimap::workbench
