// Project handling for the main window: New, Open, Save, Save As, recent projects (kept in
// QSettings) and the prompt for unsaved changes. A project is the window's state — the open
// recording, the pipeline, its parameter values and the map edits — in the project file
// format of core/pipeline/project.h, read and written through core/run as `agrimap-cli run`
// reads it, so the CLI reproduces what was saved.
#pragma once

#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "model/expected.h"
#include "run/run_spec.h"

class QAction;
class QMenu;

namespace agrimap::workbench {

class MainWindow;
class MapEditor;

class ProjectController : public QObject {
  Q_OBJECT

 public:
  ProjectController(MainWindow& window, MapEditor& editor);

  // Puts New, Open project…, Open recent, Save and Save as… into `menu` before `before`.
  void add_actions(QMenu* menu, QAction* before);

  // Opens a project without asking about unsaved changes; errors name the file and key.
  Status open(const QString& path);
  // Saves the current state to `path` (input hashes included) and makes it the project file.
  Status save(const QString& path);
  // Forgets the project: no recording, no edits, no file.
  void new_project();

  // The window's state as a run: the open recording, the pipeline, the values that differ
  // from its defaults, the edits; streams and exports of the opened project (input hashes
  // left out: save() adds them).
  run::RunSpec current() const;
  QString path() const { return path_; }
  bool dirty() const;
  // Asks whether to save unsaved changes; true when the caller may go on (saved or
  // discarded), false when the user cancelled.
  bool confirm_discard();
  QStringList recent() const;

  // Tests: answer the unsaved-changes prompt (Save, Discard or Cancel) without a dialog.
  void set_prompt_answer(std::optional<QMessageBox::StandardButton> answer) { answer_ = answer; }

 signals:
  void changed();  // the file or the dirty state may have changed (window title)

 private:
  bool save_as();
  bool save_current();
  void choose_and_open();
  void remember(const QString& path);
  void fill_recent(QMenu* menu);
  std::string state_text() const;
  void mark_clean();
  void fail(const QString& title, const std::string& error);

  MainWindow& window_;
  MapEditor& editor_;
  QString path_;             // the project file, "" when never saved
  run::RunSpec loaded_;      // what was opened (streams and exports carry over)
  std::string clean_state_;  // state_text() when last opened, saved or made new
  std::optional<QMessageBox::StandardButton> answer_;
};

}  // namespace agrimap::workbench
