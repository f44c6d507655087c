#include "edit/apply_edits.h"

#include "edit/constraint_edit.h"
#include "edit/edit_json.h"
#include "edit/lane_plan.h"
#include "pipeline/hash.h"

namespace agrimap::edit {

std::string outcome_message(const EditOutcome& o) {
  const std::string head = "edit " + std::to_string(o.index + 1) + " (" + o.what + "): ";
  if (!o.applied) return head + "does not apply: " + o.problem;
  return head + std::to_string(o.changed) + " " + o.unit + " changed";
}

EditOutcome apply_to_grids(std::size_t index, const Edit& edit,
                           const pipeline::ProductMap& products,
                           std::map<std::string, OccupancyGrid>& grids,
                           std::vector<CellChange>* changes) {
  EditOutcome o;
  o.index = index;
  o.what = describe(edit);
  auto grid = grids.find(edit.product);
  if (grid == grids.end()) {
    auto p = products.find(edit.product);
    if (p == products.end()) {
      o.problem = "the run made no product '" + edit.product + "'";
      return o;
    }
    const auto* g = p->second.get<OccupancyGrid>();
    if (!g) {
      o.problem = "product '" + edit.product + "' is a " + p->second.type_name() +
                  ", not an occupancy grid";
      return o;
    }
    grid = grids.emplace(edit.product, *g).first;
  }
  ApplyResult r = apply_edit(edit.op, grid->second);
  o.covered = r.covered;
  o.changed = r.changes.size();
  if (r.covered == 0) {
    o.problem = "it lies outside the grid '" + edit.product + "'";
    return o;
  }
  o.applied = true;
  if (changes) *changes = std::move(r.changes);
  return o;
}

std::vector<EditOutcome> apply_edits(pipeline::ProductMap& products,
                                     const std::vector<Edit>& edits) {
  std::vector<EditOutcome> outcomes;
  std::map<std::string, OccupancyGrid> grids;
  std::map<std::string, std::vector<std::string>> applied;     // product -> edit texts
  std::map<std::string, std::vector<std::size_t>> lane_edits;  // product -> edit indices
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (std::holds_alternative<PoseConstraintEdit>(edits[i].op)) {
      outcomes.push_back(check_constraint_edit(i, edits[i], products));  // the run applied it
      continue;
    }
    if (std::holds_alternative<LaneEdit>(edits[i].op)) {
      lane_edits[edits[i].product].push_back(i);
      outcomes.emplace_back();  // filled below
      continue;
    }
    outcomes.push_back(apply_to_grids(i, edits[i], products, grids));
    if (outcomes.back().applied) applied[edits[i].product].push_back(edit_to_text(edits[i]));
  }
  for (auto& [name, grid] : grids) {
    if (!applied.count(name)) continue;
    pipeline::Hasher h;
    h.add(products.at(name).key()).add("edits");
    for (const auto& text : applied[name]) h.add(text);
    products[name] = pipeline::Product::make(std::move(grid), h.digest());
  }
  for (const auto& [name, indices] : lane_edits) {
    LaneEditsResult r = apply_lane_edits(products, edits, name, indices);
    std::vector<std::string> texts;
    for (std::size_t k = 0; k < indices.size(); ++k) {
      outcomes[indices[k]] = r.outcomes[k];
      if (r.outcomes[k].applied) texts.push_back(edit_to_text(edits[indices[k]]));
    }
    if (r.plan && !texts.empty()) put_lane_plan(products, name, *r.plan, texts);
  }
  return outcomes;
}

}  // namespace agrimap::edit
