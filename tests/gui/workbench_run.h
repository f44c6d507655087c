// Runs the workbench's open session to the end, as the Run button does, for the GUI tests.
#pragma once

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>

#include "workbench/main_window.h"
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

}  // namespace agrimap::gui_test
