// Runs the workbench's open session to the end, as the Run button does, for the GUI tests.
#pragma once

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <memory>
#include <string>

#include "workbench/main_window.h"
#include "workbench/map_editor.h"
#include "workbench/project_controller.h"
#include "workbench/session_worker.h"

namespace agrimap::gui_test {

// True when the run finished (state done) within `timeout_ms`.
inline bool run_to_end(workbench::MainWindow& window, int timeout_ms = 600000) {
  QSignalSpy stopped(window.worker(), &workbench::SessionWorker::stopped);
  window.worker()->wait_idle();
  stopped.clear();
  window.worker()->run();
  const bool ok = QTest::qWaitFor(
      [&] {
        return !stopped.isEmpty() && stopped.last().at(1).value<workbench::SessionResult>().state ==
                                         pipeline::RunState::kDone;
      },
      timeout_ms);
  // The spy hears the worker thread at once; the window's queued copy of the signal (which
  // shows the products) comes after. Let it through.
  QCoreApplication::processEvents();
  QTest::qWait(50);
  return ok;
}

// A 1400 x 900 main window, shown, with `project` opened and run to the end, on its Map tab;
// an empty string, or what failed.
inline std::string open_and_run(std::unique_ptr<workbench::MainWindow>& window,
                                const pipeline::PluginRegistry& registry, const QString& project) {
  window = std::make_unique<workbench::MainWindow>(registry);
  window->set_error_dialogs(false);
  window->resize(1400, 900);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return "the window was not exposed";
  if (Status s = window->projects()->open(project); !s.ok()) return s.error();
  if (!run_to_end(*window)) return "the run did not finish";
  window->views()->setCurrentWidget(window->map_editor());
  return {};
}

}  // namespace agrimap::gui_test
