#include "workbench/log_dock.h"

#include <QDateTime>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextCursor>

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

QColor LogDock::colour(int level) const {
  switch (static_cast<pipeline::LogLevel>(level)) {
    case pipeline::LogLevel::kWarning:
      return QColor(0xb2, 0x6a, 0x00);  // amber, readable on the light and the dark palette
    case pipeline::LogLevel::kError:
      return QColor(0xd3, 0x2f, 0x2f);
    default:
      return text_->palette().color(QPalette::Text);
  }
}

void LogDock::append(int level, const QString& source, const QString& message) {
  const auto lvl = static_cast<pipeline::LogLevel>(level);
  if (lvl == pipeline::LogLevel::kDebug && !verbose_) return;
  const QString time = QTime::currentTime().toString("HH:mm:ss");
  const QString line =
      QString("%1 %2 [%3] %4")
          .arg(time, QString(pipeline::level_name(lvl)).leftJustified(7), source, message);
  // Every line gets its colour explicitly: a line appended after a coloured one would
  // otherwise inherit the colour of the character before it.
  QScrollBar* bar = text_->verticalScrollBar();
  const bool at_end = bar->value() == bar->maximum();
  QTextCharFormat format;
  format.setForeground(colour(level));
  QTextCursor cursor(text_->document());
  cursor.movePosition(QTextCursor::End);
  if (!text_->document()->isEmpty()) cursor.insertBlock();
  cursor.insertText(line, format);
  if (at_end) bar->setValue(bar->maximum());
  if (lvl == pipeline::LogLevel::kWarning) ++warnings_;
  if (lvl == pipeline::LogLevel::kError) ++errors_;
  if (warnings_ + errors_ > 0) {
    setWindowTitle(tr("Log (warnings %1, errors %2)").arg(warnings_).arg(errors_));
  }
}

QString LogDock::text() const { return text_->toPlainText(); }

QColor LogDock::line_colour(int line) const {
  const QTextBlock block = text_->document()->findBlockByNumber(line);
  if (!block.isValid() || block.text().isEmpty()) return {};
  QTextCursor cursor(block);
  cursor.movePosition(QTextCursor::NextCharacter);
  return cursor.charFormat().foreground().color();
}

}  // namespace agrimap::workbench
