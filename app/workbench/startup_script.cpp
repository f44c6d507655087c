#include "workbench/startup_script.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QTabWidget>
#include <QTimer>
#include <cstdio>

#include "render/vtk_view.h"
#include "workbench/dataset_dock.h"
#include "workbench/main_window.h"
#include "workbench/pipeline_dock.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"
#include "workbench/timeline.h"

namespace agrimap::workbench {

StartupScript::StartupScript(MainWindow& window, CommandLine command_line, QObject* parent)
    : QObject(parent), window_(window), cl_(std::move(command_line)) {
  timeout_.setSingleShot(true);
  timeout_.setInterval(600 * 1000);
  connect(&timeout_, &QTimer::timeout, this,
          [this] { fail(tr("timed out waiting for the pipeline or the view")); });
}

void StartupScript::start() {
  if (!cl_.screenshot.isEmpty()) timeout_.start();
  if (!cl_.project.isEmpty()) {
    // The project's file, pipeline, parameters and edits; --set overrides on the command
    // line apply on top.
    if (Status st = window_.projects()->open(cl_.project); !st.ok()) {
      return fail(QString::fromStdString(st.error()));
    }
  }
  if (!cl_.open.isEmpty()) {
    if (Status st = window_.open_file(cl_.open); !st.ok()) {
      return fail(QString::fromStdString(st.error()));
    }
  }
  PipelineDock* dock = window_.pipeline_dock();
  if (!cl_.pipeline.isEmpty() && !dock->select_pipeline(cl_.pipeline.toStdString())) {
    return fail(tr("unknown pipeline '%1'").arg(cl_.pipeline));
  }
  if (!cl_.preset.isEmpty() && !dock->select_preset(cl_.preset.toStdString())) {
    return fail(tr("--preset: pipeline '%1' has no preset '%2'")
                    .arg(QString::fromStdString(dock->pipeline_id()), cl_.preset));
  }
  if (!cl_.sets.empty()) {
    const auto issues = dock->apply_overrides(cl_.sets);
    if (!issues.empty()) {
      return fail(QString("--set %1: %2")
                      .arg(QString::fromStdString(issues[0].key),
                           QString::fromStdString(issues[0].message)));
    }
  }
  if (cl_.run) {
    if (dock->pipeline_id().empty()) return fail(tr("--run: no pipeline plugin is available"));
    running_ = true;
    connect(window_.worker(), &SessionWorker::opened, this, [this](const QString& error) {
      if (!error.isEmpty()) fail(error);
    });
    connect(window_.worker(), &SessionWorker::stopped, this, &StartupScript::on_stopped);
    dock->run();
    return;
  }
  if (!cl_.screenshot.isEmpty()) capture();
}

void StartupScript::on_stopped(const SessionSnapshot& s, const SessionResult& r) {
  if (!running_ || r.state == pipeline::RunState::kIdle) return;  // e.g. the open's report
  running_ = false;
  if (r.state != pipeline::RunState::kDone) {
    return fail(tr("run stopped (%1): %2")
                    .arg(pipeline::state_name(r.state), QString::fromStdString(r.error)));
  }
  std::fprintf(stderr, "agrimap: run done, %zu frames, %zu products\n", s.frames_done,
               s.products.size());
  if (!cl_.screenshot.isEmpty()) capture();
}

void StartupScript::capture() {
  // Queued session commands may still change the docks (buttons, status): let them settle.
  if (window_.worker()->busy()) {
    connect(window_.worker(), &SessionWorker::busy_changed, this, &StartupScript::capture,
            Qt::SingleShotConnection);
    return;
  }
  if (cl_.frame >= 0) window_.dataset_dock()->timeline()->set_frame(cl_.frame);
  if (cl_.tab == "map") {  // a widget, painted by grab(): no GL frame to wait for
    window_.views()->setCurrentIndex(1);
    QTimer::singleShot(0, this, &StartupScript::save);
    return;
  }
  // The products are already layers (MainWindow handles `stopped` first); ask for a frame
  // and take the first one drawn in full after this point.
  capturing_ = true;
  connect(window_.view(), &render::VtkView::frame_rendered, this, &StartupScript::on_frame,
          Qt::UniqueConnection);
  window_.view()->update();
}

void StartupScript::on_frame() {
  const render::VtkView* view = window_.view();
  if (!capturing_ || done_) return;
  if (view->interacting() || !view->last_frame_full()) {
    window_.view()->update();
    return;
  }
  capturing_ = false;
  save();
}

void StartupScript::save() {
  const QImage shot = window_.screenshot();
  // The 3D area must show VTK's picture: an all-black area means the GL hand-over failed.
  const QRect area = cl_.tab == "map" ? shot.rect()
                                      : QRect(window_.view()->mapTo(&window_, QPoint(0, 0)),
                                              window_.view()->size());
  std::size_t dark = 0, total = 0;
  for (int y = area.top(); y <= area.bottom(); y += 4) {
    for (int x = area.left(); x <= area.right(); x += 4) {
      const QRgb c = shot.pixel(x, y);
      dark += qRed(c) < 8 && qGreen(c) < 8 && qBlue(c) < 8;
      ++total;
    }
  }
  if (total == 0 || dark * 2 > total) return fail(tr("the 3D view rendered black"));
  const QFileInfo target(cl_.screenshot);
  QDir().mkpath(target.absolutePath());
  if (!shot.save(target.absoluteFilePath(), "PNG")) {
    return fail(tr("cannot write %1").arg(target.absoluteFilePath()));
  }
  std::fprintf(stderr, "agrimap: saved %s (%dx%d, %zu points drawn)\n",
               qPrintable(target.absoluteFilePath()), shot.width(), shot.height(),
               window_.view()->drawn_points());
  done_ = true;
  emit finished(0);
}

void StartupScript::fail(const QString& message) {
  std::fprintf(stderr, "agrimap: error: %s\n", qPrintable(message));
  if (cl_.screenshot.isEmpty() || done_) return;  // interactive: the window stays up
  done_ = true;
  emit finished(1);
}

}  // namespace agrimap::workbench
