// The edits of a workbench session with undo and redo, over working copies of the grids
// they change, and of the lane graphs (re-planned from the base after each lane edit, undo
// and redo: a lane graph is small, so they need no change records). The GUI's QUndoStack drives it
// (one QUndoCommand per push); the list of edits in effect is what the project file stores.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "edit/apply_edits.h"
#include "edit/grid_edit.h"
#include "edit/lane_plan.h"
#include "model/expected.h"
#include "pipeline/product.h"

namespace agrimap::edit {

class EditStack {
 public:
  // New products (after a run): the working grids are copied afresh from them and every
  // edit in effect is applied again in order. One outcome per edit in effect.
  std::vector<EditOutcome> rebase(const pipeline::ProductMap& products);
  // Replaces all edits by `edits`, all in effect (a project was loaded); the undo history
  // is dropped. They apply to the products of the last rebase().
  std::vector<EditOutcome> reset(const std::vector<Edit>& edits);
  // Applies `edit` and puts it on top, dropping the redo history. When it does not apply
  // (see EditOutcome::problem) the stack is left unchanged and the problem returned.
  Expected<EditOutcome> push(Edit edit);
  bool undo();  // false when there is nothing to undo
  bool redo();  // false when there is nothing to redo
  bool can_undo() const { return done_ > 0; }
  bool can_redo() const { return done_ < entries_.size(); }
  std::size_t done() const { return done_; }  // edits in effect

  std::vector<Edit> edits() const;  // the edits in effect, oldest first
  // The edited grid of a product, or nullptr when no edit in effect touched it.
  const OccupancyGrid* grid(const std::string& product) const;
  // The edited lane graph and re-planned lanes of a product, or nullptr when no lane edit in
  // effect touched it.
  const LanePlan* lane_plan(const std::string& product) const;
  const pipeline::ProductMap& base() const { return base_; }

 private:
  struct Entry {
    Edit edit;
    std::vector<CellChange> changes;  // empty when it did not apply to the current base
  };
  EditOutcome apply(std::size_t i);
  // Re-applies the lane edits on `product` among entries_[0, end) from the base; the outcome
  // of the last one (entries_[end - 1] when it is one).
  EditOutcome replan(const std::string& product, std::size_t end);

  pipeline::ProductMap base_;
  std::map<std::string, OccupancyGrid> grids_;
  std::map<std::string, LanePlan> lanes_;
  std::vector<Entry> entries_;
  std::size_t done_ = 0;  // entries_[0, done_) are in effect
};

}  // namespace agrimap::edit
