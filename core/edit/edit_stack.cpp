#include "edit/edit_stack.h"

#include <utility>

#include "edit/constraint_edit.h"

namespace agrimap::edit {

EditOutcome EditStack::apply(std::size_t i) {
  Entry& e = entries_[i];
  e.changes.clear();
  if (std::holds_alternative<LaneEdit>(e.edit.op)) return replan(e.edit.product, i + 1);
  if (std::holds_alternative<PoseConstraintEdit>(e.edit.op)) {
    return check_constraint_edit(i, e.edit, base_);  // the re-run applies it
  }
  return apply_to_grids(i, e.edit, base_, grids_, &e.changes);
}

EditOutcome EditStack::replan(const std::string& product, std::size_t end) {
  std::vector<Edit> edits;
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < end && i < entries_.size(); ++i) {
    const Edit& e = entries_[i].edit;
    if (e.product != product || !std::holds_alternative<LaneEdit>(e.op)) continue;
    indices.push_back(edits.size());
    edits.push_back(e);
  }
  lanes_.erase(product);
  if (indices.empty()) return {};
  LaneEditsResult r = apply_lane_edits(base_, edits, product, indices);
  EditOutcome last = r.outcomes.back();
  last.index = end - 1;
  if (r.plan) lanes_[product] = std::move(*r.plan);
  return last;
}

std::vector<EditOutcome> EditStack::rebase(const pipeline::ProductMap& products) {
  base_ = products;
  grids_.clear();
  lanes_.clear();
  std::vector<EditOutcome> out;
  for (std::size_t i = 0; i < done_; ++i) out.push_back(apply(i));
  // Redo entries recorded changes against the old grids: recompute them when redone.
  for (std::size_t i = done_; i < entries_.size(); ++i) entries_[i].changes.clear();
  return out;
}

std::vector<EditOutcome> EditStack::reset(const std::vector<Edit>& edits) {
  entries_.clear();
  for (const auto& e : edits) entries_.push_back({e, {}});
  done_ = entries_.size();
  return rebase(pipeline::ProductMap(base_));
}

Expected<EditOutcome> EditStack::push(Edit edit) {
  entries_.resize(done_);
  entries_.push_back({std::move(edit), {}});
  EditOutcome o = apply(done_);
  if (!o.applied) {
    entries_.pop_back();
    return Error{outcome_message(o)};
  }
  ++done_;
  return o;
}

bool EditStack::undo() {
  if (!can_undo()) return false;
  --done_;
  Entry& e = entries_[done_];
  if (std::holds_alternative<LaneEdit>(e.edit.op)) {
    (void)replan(e.edit.product, done_);
    return true;
  }
  if (auto g = grids_.find(e.edit.product); g != grids_.end()) {
    revert_changes(e.changes, g->second);
  }
  return true;
}

bool EditStack::redo() {
  if (!can_redo()) return false;
  (void)apply(done_);  // one that no longer applies is redone as a no-op, like on rebase
  ++done_;
  return true;
}

std::vector<Edit> EditStack::edits() const {
  std::vector<Edit> out;
  for (std::size_t i = 0; i < done_; ++i) out.push_back(entries_[i].edit);
  return out;
}

const LanePlan* EditStack::lane_plan(const std::string& product) const {
  auto p = lanes_.find(product);
  return p == lanes_.end() ? nullptr : &p->second;
}

const OccupancyGrid* EditStack::grid(const std::string& product) const {
  auto g = grids_.find(product);
  return g == grids_.end() ? nullptr : &g->second;
}

}  // namespace agrimap::edit
