// The Log dock: messages from the session's Context (any thread) and from the workbench.
// Warnings are amber and errors red, and the dock's title counts them, so a warning such as
// global SLAM's corridor (degeneracy) warning is not lost among the info lines of a run.
#pragma once

#include <QColor>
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
  int warnings() const { return warnings_; }
  int errors() const { return errors_; }
  QColor line_colour(int line) const;  // of the line's text (tests); invalid without it

 private:
  QColor colour(int level) const;

  QPlainTextEdit* text_;
  bool verbose_ = false;
  int warnings_ = 0, errors_ = 0;
};

}  // namespace agrimap::workbench
