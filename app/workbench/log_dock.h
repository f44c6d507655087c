// The Log dock: messages from the session's Context (any thread) and from the workbench.
#pragma once

#include <QDockWidget>

class QPlainTextEdit;

namespace agrimap::workbench {

class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogDock(QWidget* parent = nullptr);
  // `level` is a pipeline::LogLevel. Call on the UI thread (signals from the worker are
  // queued here by Qt); debug lines are kept out unless verbose.
  void append(int level, const QString& source, const QString& message);
  void set_verbose(bool verbose) { verbose_ = verbose; }
  QString text() const;  // (tests)

 private:
  QPlainTextEdit* text_;
  bool verbose_ = false;
};

}  // namespace agrimap::workbench
