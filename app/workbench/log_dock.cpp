#include "workbench/log_dock.h"

#include <QDateTime>
#include <QPlainTextEdit>

#include "pipeline/context.h"

namespace agrimap::workbench {

LogDock::LogDock(QWidget* parent) : QDockWidget(tr("Log"), parent) {
  setObjectName("log_dock");
  text_ = new QPlainTextEdit;
  text_->setReadOnly(true);
  text_->setMaximumBlockCount(5000);  // a long run must not grow the log without bound
  text_->setFont(QFont("Monospace", 9));
  setWidget(text_);
}

void LogDock::append(int level, const QString& source, const QString& message) {
  const auto lvl = static_cast<pipeline::LogLevel>(level);
  if (lvl == pipeline::LogLevel::kDebug && !verbose_) return;
  const QString time = QTime::currentTime().toString("HH:mm:ss");
  text_->appendPlainText(
      QString("%1 %2 [%3] %4")
          .arg(time, QString(pipeline::level_name(lvl)).leftJustified(7), source, message));
}

QString LogDock::text() const { return text_->toPlainText(); }

}  // namespace agrimap::workbench
