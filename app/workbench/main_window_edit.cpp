// The main window's menus for projects, export, settings, undo/redo and the run shortcuts,
// kept apart from main_window.cpp so that the docks' wiring stays readable.
#include <QAction>
#include <QCloseEvent>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QUndoStack>

#include "io/provenance.h"
#include "pipeline/hash.h"
#include "render/vtk_view.h"
#include "run/run_export.h"
#include "workbench/dataset_dock.h"
#include "workbench/export_dialog.h"
#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/product_layers.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"
#include "workbench/settings_dialog.h"
#include "workbench/stream_layers.h"

namespace agrimap::workbench {

void MainWindow::build_edit_menus() {
  QMenu* file = menuBar()->actions().front()->menu();
  projects_->add_actions(file, file->actions().front());
  QAction* quit = file->actions().back();
  QAction* export_action = new QAction(tr("&Export…"), file);
  export_action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(export_action, &QAction::triggered, this, &MainWindow::show_export_dialog);
  QAction* settings = new QAction(tr("Se&ttings…"), file);
  connect(settings, &QAction::triggered, this, [this] { SettingsDialog(this).exec(); });
  file->insertActions(quit, {export_action, settings});
  file->insertSeparator(quit);

  QMenu* edit = new QMenu(tr("&Edit"), this);
  menuBar()->insertMenu(menuBar()->actions().at(1), edit);
  QAction* undo = map_editor_->undo_stack()->createUndoAction(edit, tr("&Undo"));
  undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  QAction* redo = map_editor_->undo_stack()->createRedoAction(edit, tr("&Redo"));
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addActions({undo, redo});

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  const auto when_ready = [this](auto fn) {
    return [this, fn] {
      if (pipeline_dock_->session_ready() && !worker_->busy()) fn();
    };
  };
  run->addAction(tr("&Step"), QKeySequence(Qt::Key_F10), when_ready([this] { worker_->step(); }));
  run->addAction(tr("&Run to the end"), QKeySequence(Qt::Key_F5),
                 when_ready([this] { pipeline_dock_->run(); }));
  run->addAction(tr("&Pause"), QKeySequence(Qt::Key_F6), this, [this] { worker_->pause(); });
  run->addAction(tr("Re&set"), QKeySequence(Qt::CTRL | Qt::Key_R),
                 when_ready([this] { worker_->reset(); }));
}

void MainWindow::show_export_dialog() {
  // The products a project names (else the pipeline's) are ticked at first.
  const run::RunSpec spec = projects_->current();
  io::ExportProvenance provenance;
  if (spec.pipeline) {
    std::map<std::string, std::string> hashes;
    for (const auto& in : spec.inputs) {
      if (auto hash = pipeline::file_hash_text(in.path); hash.ok()) hashes[in.path] = *hash;
    }
    provenance = run::make_provenance(*spec.pipeline, pipeline_dock_->values(), hashes);
  }
  ExportDialog dialog(map_editor_->edited_products(), spec.export_names(), provenance, this);
  if (!dataset_path_.isEmpty()) {
    dialog.set_folder(QFileInfo(dataset_path_).absolutePath() + "/export");
  }
  dialog.exec();
}

void MainWindow::close_file() {
  worker_->close();
  dataset_.reset();
  dataset_path_.clear();
  last_ = SessionSnapshot{};
  products_->clear();
  for (const auto& id : view_->layer_ids()) view_->remove_layer(id);
  dataset_dock_->set_dataset(nullptr);
  streams_->set_dataset(nullptr);
  pipeline_dock_->set_dataset(nullptr);
  map_editor_->show_products({}, {});
  update_title();
}

void MainWindow::update_title() {
  QString name = projects_->path().isEmpty() ? QFileInfo(dataset_path_).fileName()
                                             : QFileInfo(projects_->path()).fileName();
  if (name.isEmpty()) name = tr("untitled");
  setWindowTitle(tr("%1%2 — agrimap workbench").arg(name, projects_->dirty() ? "*" : ""));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!projects_->confirm_discard()) {
    e->ignore();
    return;
  }
  QMainWindow::closeEvent(e);
}

}  // namespace agrimap::workbench
