#include "workbench/edit_command.h"

#include <QCoreApplication>

namespace agrimap::workbench {

namespace {
QString label(const edit::Edit& e) {
  const char* kind = edit::kind_name(e.op);
  const QString product = QString::fromStdString(e.product);
  if (std::string(kind) == "stroke") {
    return QCoreApplication::translate("EditCommand", "Brush stroke on %1").arg(product);
  }
  if (std::string(kind) == "line") {
    return QCoreApplication::translate("EditCommand", "Line on %1").arg(product);
  }
  if (const auto* c = std::get_if<PoseConstraintEdit>(&e.op)) {
    return c->kind == PoseConstraintEdit::Kind::kAdd
               ? QCoreApplication::translate("EditCommand", "Loop closure added on %1").arg(product)
               : QCoreApplication::translate("EditCommand", "Loop closure rejected on %1")
                     .arg(product);
  }
  if (std::holds_alternative<edit::LaneEdit>(e.op)) {
    return QCoreApplication::translate("EditCommand", "Lane edit %1 on %2")
        .arg(QString::fromLatin1(kind), product);
  }
  return QCoreApplication::translate("EditCommand", "Close row gaps on %1").arg(product);
}
}  // namespace

EditCommand::EditCommand(edit::EditStack& stack, const edit::Edit& applied,
                         std::function<void()> changed)
    : QUndoCommand(label(applied)), stack_(stack), changed_(std::move(changed)) {}

void EditCommand::undo() {
  stack_.undo();
  changed_();
}

void EditCommand::redo() {
  if (first_) {
    first_ = false;  // EditStack::push already applied it
  } else {
    stack_.redo();
  }
  changed_();
}

}  // namespace agrimap::workbench
