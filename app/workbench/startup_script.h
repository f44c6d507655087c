// Carries out the command line on a shown MainWindow: open, choose the pipeline, apply
// --set, --run, and for --screenshot wait for a full (unbudgeted) frame, save the window and
// finish with an exit code. Without --screenshot, errors are printed and the GUI stays up.
#pragma once

#include <QObject>
#include <QTimer>

#include "workbench/command_line.h"
#include "workbench/session_snapshot.h"

namespace agrimap::workbench {

class MainWindow;

class StartupScript : public QObject {
  Q_OBJECT

 public:
  StartupScript(MainWindow& window, CommandLine command_line, QObject* parent = nullptr);
  void start();  // after window.show(), from the event loop
  // [s] how long --screenshot may take in total before it gives up.
  void set_timeout(int seconds) { timeout_.setInterval(seconds * 1000); }

 signals:
  void finished(int exit_code);  // --screenshot only: 0 saved, 1 failed

 private:
  void fail(const QString& message);
  void on_stopped(const SessionSnapshot& s, const SessionResult& r);
  void capture();
  void on_frame();
  void save();

  MainWindow& window_;
  CommandLine cl_;
  QTimer timeout_;
  bool running_ = false;    // waiting for --run to end
  bool capturing_ = false;  // waiting for a full frame after the last change
  bool done_ = false;
};

}  // namespace agrimap::workbench
