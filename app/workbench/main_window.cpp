#include "workbench/main_window.h"
#include "workbench/plugin_text.h"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QStatusBar>
#include <QTabWidget>

#include "edit/constraint_edit.h"
#include "model/cloud.h"
#include "render/map_view.h"
#include "render/vtk_view.h"
#include "workbench/dataset_dock.h"
#include "workbench/imu_plot.h"
#include "workbench/inspector_dock.h"
#include "workbench/layers_dock.h"
#include "workbench/log_dock.h"
#include "workbench/map_editor.h"
#include "workbench/pipeline_dock.h"
#include "workbench/product_layers.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"
#include "workbench/status_panel.h"
#include "workbench/stream_layers.h"
#include "workbench/sweep_dock.h"
#include "workbench/timeline.h"
#include "workbench/view_controller.h"
#include "workbench/view_panel.h"

namespace agrimap::workbench {

MainWindow::MainWindow(const pipeline::PluginRegistry& registry, QWidget* parent)
    : QMainWindow(parent), registry_(registry), worker_(std::make_unique<SessionWorker>()) {
  setWindowTitle(tr("agrimap workbench"));
  setAcceptDrops(true);
  view_ = new render::VtkView;
  map_editor_ = new MapEditor;
  tabs_ = new QTabWidget;
  tabs_->setObjectName("views");
  view_panel_ = new ViewPanel(view_);
  tabs_->addTab(view_panel_, tr("3D"));
  tabs_->addTab(map_editor_, tr("Map"));
  setCentralWidget(tabs_);
  products_ = std::make_unique<ProductLayers>(*view_);
  dataset_dock_ = new DatasetDock(this);
  pipeline_dock_ = new PipelineDock(registry, *worker_, this);
  layers_dock_ = new LayersDock(*view_, this);
  log_dock_ = new LogDock(this);
  addDockWidget(Qt::LeftDockWidgetArea, dataset_dock_);
  addDockWidget(Qt::LeftDockWidgetArea, pipeline_dock_);
  addDockWidget(Qt::RightDockWidgetArea, layers_dock_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
  inspector_dock_ = new InspectorDock(this);
  addDockWidget(Qt::RightDockWidgetArea, inspector_dock_);
  viewing_ = new ViewController({*view_, *worker_, registry, *pipeline_dock_,
                                 *dataset_dock_->timeline(), *inspector_dock_, *layers_dock_},
                                this);
  // [px] initial sizes: the left column holds the parameter panel, so it gets the width.
  resizeDocks({dataset_dock_, layers_dock_}, {400, 380}, Qt::Horizontal);
  resizeDocks({layers_dock_, inspector_dock_}, {260, 640}, Qt::Vertical);
  resizeDocks({dataset_dock_, pipeline_dock_, log_dock_}, {210, 560, 100}, Qt::Vertical);
  build_menus();
  projects_ = new ProjectController(*this, *map_editor_);
  status_ = new StatusPanel(statusBar());
  build_edit_menus();
  SweepDock::install(this);  // sweep_dock.h: File > Open sweep table, a hidden dock

  connect(worker_.get(), &SessionWorker::progress, this,
          [this](const SessionSnapshot& s) { products_->show(s.products, s.shown); });
  connect(worker_.get(), &SessionWorker::progress, this, [this](const SessionSnapshot& s) {
    last_ = s;
    map_editor_->show_products(s.products, s.shown, false);
    status_->show_snapshot(s, dataset_dock_->timeline()->start());
  });
  connect(worker_.get(), &SessionWorker::stopped, this, [this](const SessionSnapshot& s) {
    last_ = s;
    map_editor_->show_products(s.products, s.shown, s.finished);
    status_->show_snapshot(s, dataset_dock_->timeline()->start());
  });
  connect(map_editor_, &MapEditor::log, log_dock_, &LogDock::append);
  // Pose-graph corrections are an input of the pipeline's step: the session re-runs the
  // global steps when they change (an unchanged set is a no-op).
  const auto feed_edits = [this] {
    worker_->set_input(kPoseGraphEditsInput, edit::pose_graph_edits_product(map_editor_->edits()));
  };
  connect(map_editor_, &MapEditor::edits_changed, this, feed_edits);
  connect(worker_.get(), &SessionWorker::opened, this, feed_edits);
  streams_ = new StreamLayers(*view_, this);
  connect(dataset_dock_, &DatasetDock::stream_toggled, this, [this](const QString& name, bool on) {
    const QString problem = streams_->set_shown(name.toStdString(), on);
    if (problem.isEmpty()) return;
    log(pipeline::LogLevel::kWarning, problem);
    dataset_dock_->set_stream_shown(name, false);
  });
  connect(dataset_dock_->timeline(), &Timeline::cursor_moved, streams_, [this](double stamp) {
    streams_->set_cursor(stamp);
    dataset_dock_->imu_plot()->set_cursor(stamp);
  });
  connect(streams_, &StreamLayers::imu_series, dataset_dock_->imu_plot(), &ImuPlot::set_series);
  connect(viewing_, &ViewController::ghost_changed, this,
          [this](std::shared_ptr<const Cloud> cloud, QColor colour) {
            std::vector<QPointF> points;
            if (cloud) {
              points.reserve(cloud->size());
              for (const auto& p : *cloud) points.emplace_back(p.x, p.y);
            }
            map_editor_->view()->set_overlay_points(std::move(points), colour);
          });
  connect(map_editor_->view(), &render::MapView::cursor_moved, status_, &StatusPanel::show_cursor);
  connect(map_editor_->view(), &render::MapView::cursor_left, status_, &StatusPanel::clear_cursor);
  connect(projects_, &ProjectController::changed, this, &MainWindow::update_title);
  connect(worker_.get(), &SessionWorker::param_checked, this, &MainWindow::update_title);
  connect(worker_.get(), &SessionWorker::stopped, this,
          [this](const SessionSnapshot& s, const SessionResult& r) {
            products_->show(s.products, s.shown);
            if (r.state == pipeline::RunState::kFailed) {
              log(pipeline::LogLevel::kError, QString::fromStdString(r.error));
            }
          });
  connect(worker_.get(), &SessionWorker::log, log_dock_, &LogDock::append);
  connect(view_, &render::VtkView::frame_rendered, this, [this](double ms) {
    statusBar()->showMessage(tr("%1 of %2 points, %3 ms")
                                 .arg(QLocale().toString(qulonglong(view_->drawn_points())),
                                      QLocale().toString(qulonglong(view_->total_points())))
                                 .arg(ms, 0, 'f', 0));
  });
  for (const auto& f : registry.failures()) {
    log(pipeline::LogLevel::kWarning,
        tr("plugin %1 not loaded: %2")
            .arg(QString::fromStdString(f.path), QString::fromStdString(f.reason)));
  }
  if (registry.plugins().empty()) {
    log(pipeline::LogLevel::kWarning,
        tr("no pipeline plugins in %1")
            .arg(QString::fromStdString(pipeline::default_plugin_dir())));
  }
}

MainWindow::~MainWindow() {
  worker_.reset();  // joins the session thread while the docks it reports to still exist
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open…"), this, &MainWindow::choose_file);
  open->setShortcut(QKeySequence::Open);
  // The simulators make a recording with ground truth (agrisim): chosen here, run as a method.
  QMenu* simulate = file->addMenu(tr("&Simulate"));
  for (const auto& entry : registry_.plugins()) {
    for (const auto& def : entry.pipelines) {
      if (!def->inputs.empty()) continue;
      const std::string id = def->id;
      QAction* a = simulate->addAction(plugin_text(def->label), this, [this, id] {
        pipeline_dock_->select_pipeline(id);
        pipeline_dock_->raise();
      });
      a->setToolTip(plugin_text(def->description));
    }
  }
  simulate->setEnabled(!simulate->isEmpty());
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset camera"), view_, &render::VtkView::reset_camera);
  view->addSeparator();
  for (QDockWidget* d :
       {static_cast<QDockWidget*>(dataset_dock_), static_cast<QDockWidget*>(pipeline_dock_),
        static_cast<QDockWidget*>(layers_dock_), static_cast<QDockWidget*>(log_dock_),
        static_cast<QDockWidget*>(inspector_dock_)}) {
    view->addAction(d->toggleViewAction());
  }
}

void MainWindow::choose_file() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open a recording"), QString(),
                                   tr("Point clouds (*.pcd *.ply *.bin);;All files (*)"));
  if (!path.isEmpty()) (void)open_file(path);
}

Status MainWindow::open_file(const QString& path) {
  auto opened = io::open_dataset(path.toStdString());
  if (!opened.ok()) {
    log(pipeline::LogLevel::kError, QString::fromStdString(opened.error()));
    if (error_dialogs_) {
      QMessageBox::warning(this, tr("Cannot open"), QString::fromStdString(opened.error()));
    }
    return Error{opened.error()};
  }
  dataset_ = *opened;
  dataset_path_ = QFileInfo(path).absoluteFilePath();
  last_ = SessionSnapshot{};
  map_editor_->show_products({}, {});
  status_->clear();
  products_->clear();
  for (const auto& id : view_->layer_ids()) view_->remove_layer(id);
  dataset_dock_->set_dataset(dataset_.get());
  streams_->set_dataset(dataset_);
  show_first_cloud();
  viewing_->set_dataset(dataset_);
  pipeline_dock_->set_dataset(dataset_);
  update_title();
  log(pipeline::LogLevel::kInfo,
      tr("opened %1 (%2 streams)").arg(path).arg(dataset_->streams().size()));
  return {};
}

void MainWindow::show_first_cloud() {
  for (const auto& s : dataset_->streams()) {
    if (s.type != "PointCloud2" || !s.readable || s.count == 0) continue;
    pipeline::Context ctx;
    ctx.set_log_callback([this](const pipeline::LogEntry& e) {
      log_dock_->append(static_cast<int>(e.level), QString::fromStdString(e.source),
                        QString::fromStdString(e.message));
    });
    auto product = dataset_->read(s.name, 0, ctx);
    if (!product.ok()) {
      log(pipeline::LogLevel::kError, QString::fromStdString(product.error()));
      return;
    }
    if (auto frame = product->shared<PointCloudFrame>(); frame && frame->cloud) {
      view_->set_cloud_layer("input", frame, render::default_color_mode(*frame));
      view_->reset_camera();
    }
    return;
  }
}

QImage MainWindow::screenshot() {
  QPixmap shot = grab();
  if (view_->isVisible()) {  // the Map tab is painted by grab() alone
    const QImage gl = view_->grabFramebuffer();
    QPainter painter(&shot);
    painter.drawImage(QRect(view_->mapTo(this, QPoint(0, 0)), view_->size()), gl);
    painter.end();
  }
  return shot.toImage();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  e->acceptProposedAction();
  (void)open_file(urls.first().toLocalFile());
}

void MainWindow::log(pipeline::LogLevel level, const QString& message) {
  log_dock_->append(static_cast<int>(level), "workbench", message);
}

}  // namespace agrimap::workbench
