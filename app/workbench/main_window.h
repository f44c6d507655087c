// The workbench main window: the 3D view in the centre, one dock per concern (Dataset,
// Pipeline, Layers, Log), each with its own controller class. This class only wires them
// and owns file opening (menu, Ctrl+O, drag and drop, --open).
#pragma once

#include <QMainWindow>
#include <memory>

#include "io/dataset.h"
#include "model/expected.h"
#include "pipeline/context.h"
#include "pipeline/registry.h"
#include "workbench/session_snapshot.h"

namespace agrimap::render {
class VtkView;
}

class QTabWidget;

namespace agrimap::workbench {

class DatasetDock;
class InspectorDock;
class ViewController;
class LayersDock;
class LogDock;
class MapEditor;
class PipelineDock;
class ViewPanel;
class StreamLayers;
class ProjectController;
class StatusPanel;
class ProductLayers;
class SessionWorker;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const pipeline::PluginRegistry& registry, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a recording, lists its streams, shows its first cloud as layer "input" and
  // prepares a session of the selected pipeline. Errors name the file; they are logged and,
  // when error dialogs are on, shown in a message box.
  Status open_file(const QString& path);
  void set_error_dialogs(bool on) { error_dialogs_ = on; }
  bool error_dialogs() const { return error_dialogs_; }
  // Closes the recording and its session (File > New project).
  void close_file();
  QString dataset_path() const { return dataset_path_; }  // "" when none is open
  // Opens the export dialog on the current products (edits applied).
  void show_export_dialog();
  // The whole window with the 3D view's framebuffer painted in (QWidget::grab alone may
  // leave an OpenGL child blank).
  QImage screenshot();

  render::VtkView* view() const { return view_; }
  ViewPanel* view_panel() const { return view_panel_; }
  StreamLayers* stream_layers() const { return streams_; }
  PipelineDock* pipeline_dock() const { return pipeline_dock_; }
  DatasetDock* dataset_dock() const { return dataset_dock_; }
  LayersDock* layers_dock() const { return layers_dock_; }
  LogDock* log_dock() const { return log_dock_; }
  InspectorDock* inspector_dock() const { return inspector_dock_; }
  ViewController* viewing() const { return viewing_; }
  SessionWorker* worker() const { return worker_.get(); }
  MapEditor* map_editor() const { return map_editor_; }
  ProjectController* projects() const { return projects_; }
  StatusPanel* status_panel() const { return status_; }
  QTabWidget* views() const { return tabs_; }
  const pipeline::PluginRegistry& registry() const { return registry_; }

 protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;
  void closeEvent(QCloseEvent* e) override;

 private:
  void build_menus();
  void choose_file();
  void show_first_cloud();
  void log(pipeline::LogLevel level, const QString& message);
  void build_edit_menus();  // project, export, settings, edit and run menus (edit tools)
  void update_title();

  const pipeline::PluginRegistry& registry_;
  std::unique_ptr<SessionWorker> worker_;
  std::shared_ptr<io::Dataset> dataset_;
  render::VtkView* view_;
  ViewPanel* view_panel_;  // the 3D tab: view_ with its tool bar
  StreamLayers* streams_;  // the streams ticked in the Dataset dock
  std::unique_ptr<ProductLayers> products_;
  DatasetDock* dataset_dock_;
  PipelineDock* pipeline_dock_;
  LayersDock* layers_dock_;
  LogDock* log_dock_;
  // Viewing (timeline, map layers, ROI box, inspector): see view_controller.h.
  InspectorDock* inspector_dock_;
  ViewController* viewing_;
  bool error_dialogs_ = true;
  QString dataset_path_;
  QTabWidget* tabs_;
  MapEditor* map_editor_;
  ProjectController* projects_;
  StatusPanel* status_;
  SessionSnapshot last_;  // the latest products, for the export dialog
};

}  // namespace agrimap::workbench
