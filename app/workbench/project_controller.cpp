#include "workbench/project_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

#include "edit/edit_json.h"
#include "pipeline/hash.h"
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
  auto project = pipeline::load_project(path.toStdString(), lookup);
  if (!project.ok()) return Error{project.error()};
  auto edits = edit::project_edits(*project);
  if (!edits.ok()) return Error{edits.error()};
  if (project->inputs.empty()) return Error{path.toStdString() + ": the project has no inputs"};
  for (const auto& problem : pipeline::check_inputs(*project)) {
    return Error{path.toStdString() + ": " + problem};
  }
  if (Status s = window_.open_file(q(project->resolve(0))); !s.ok()) return s;
  PipelineDock* dock = window_.pipeline_dock();
  if (!dock->select_pipeline(project->pipeline_id)) {
    return Error{path.toStdString() + ": pipeline '" + project->pipeline_id + "' is not installed"};
  }
  std::vector<std::string> sets;
  for (const auto& [key, value] : project->parameters) {
    sets.push_back(key + "=" + pipeline::format_value(value));
  }
  if (const auto issues = dock->apply_overrides(sets); !issues.empty()) {
    return Error{path.toStdString() + ": parameter '" + issues[0].key + "': " + issues[0].message};
  }
  editor_.set_edits(*edits);
  loaded_ = *project;
  path_ = path;
  remember(path);
  mark_clean();
  return {};
}

pipeline::Project ProjectController::current() const {
  pipeline::Project p;
  p.file = path_.toStdString();
  const PipelineDock* dock = window_.pipeline_dock();
  p.pipeline_id = dock->pipeline_id();
  const auto def = window_.registry().find_pipeline(p.pipeline_id);
  if (def) {
    p.pipeline_version = def->version;
    const auto defaults = def->defaults();
    for (const auto& [key, value] : dock->values()) {
      auto d = defaults.find(key);
      if (d == defaults.end() || d->second != value) p.parameters[key] = value;
    }
  }
  const std::string input = window_.dataset_path().toStdString();
  if (!input.empty()) {
    p.inputs.push_back(
        {path_.isEmpty() ? input : pipeline::project_input_path(input, path_.toStdString()), ""});
  }
  if (loaded_.pipeline_id == p.pipeline_id) {
    p.streams = loaded_.streams;
    p.exports = loaded_.exports;
  }
  edit::set_project_edits(p, editor_.edits());
  return p;
}

std::string ProjectController::state_text() const {
  pipeline::Project p = current();
  if (!p.inputs.empty()) p.inputs[0].path = window_.dataset_path().toStdString();
  return pipeline::project_to_text(p);
}

bool ProjectController::dirty() const { return state_text() != clean_state_; }

void ProjectController::mark_clean() {
  clean_state_ = state_text();
  emit changed();
}

Status ProjectController::save(const QString& path) {
  const QString previous = path_;
  path_ = path;
  pipeline::Project p = current();
  if (!p.inputs.empty()) {
    auto hash = pipeline::hash_file(window_.dataset_path().toStdString());
    if (!hash.ok()) {
      path_ = previous;
      return Error{hash.error()};
    }
    p.inputs[0].hash = "xxh3:" + pipeline::to_hex(*hash);
  }
  if (Status s = pipeline::save_project(p, path.toStdString()); !s.ok()) {
    path_ = previous;
    return s;
  }
  loaded_ = p;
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
  loaded_ = pipeline::Project{};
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
