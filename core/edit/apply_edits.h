// Applying saved edits to a run's products: the GUI after each run and `agrimap-cli run`
// before export go through the same function, so both give the same cells. An edit that no
// longer applies (its product is gone, is not a grid, or the edit now lies outside it) is
// reported and skipped; the edits after it still apply.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "edit/grid_edit.h"
#include "pipeline/product.h"

namespace agrimap::edit {

// What one edit did.
struct EditOutcome {
  std::size_t index = 0;                 // position in the edit list
  std::string what;                      // describe(edit), e.g. "stroke on 'map'"
  bool applied = false;                  // false: it no longer applies, see `problem`
  std::string problem;                   // why it does not apply
  std::size_t covered = 0, changed = 0;  // cells under the edit / cells it changed
  std::string unit = "cells";            // what covered / changed count ("nodes and edges")
};
// "edit 3 (stroke on 'map'): 12 cells changed" or "edit 3 (...): does not apply: ...".
std::string outcome_message(const EditOutcome& o);

// Applies `edit` to the working copy of its product in `grids`, copying the product from
// `products` the first time. `changes` (may be null) receives what it changed.
EditOutcome apply_to_grids(std::size_t index, const Edit& edit,
                           const pipeline::ProductMap& products,
                           std::map<std::string, OccupancyGrid>& grids,
                           std::vector<CellChange>* changes = nullptr);

// Applies `edits` in order and replaces each edited grid in `products` by its edited copy,
// under a cache key derived from the original key and the edits. Lane edits (LaneEdit) go
// through apply_lane_edits() per product, in order, and put_lane_plan() (lane_plan.h).
std::vector<EditOutcome> apply_edits(pipeline::ProductMap& products,
                                     const std::vector<Edit>& edits);

}  // namespace agrimap::edit
