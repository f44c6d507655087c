// One map edit on the Qt undo stack. The edit is applied to the EditStack before the command
// is pushed (so a refused edit never reaches the undo history); QUndoStack's first redo()
// is therefore a no-op, later ones redo on the EditStack.
#pragma once

#include <QUndoCommand>
#include <functional>

#include "edit/edit_stack.h"

namespace agrimap::workbench {

class EditCommand : public QUndoCommand {
 public:
  // `changed` runs after every undo and redo (refreshes the view, marks the project).
  EditCommand(edit::EditStack& stack, const edit::Edit& applied, std::function<void()> changed);
  void undo() override;
  void redo() override;

 private:
  edit::EditStack& stack_;
  std::function<void()> changed_;
  bool first_ = true;
};

}  // namespace agrimap::workbench
