// Pose-graph corrections as project edits (issue 19): manual loop closures and rejected
// automatic ones (model/pose_graph_2d.h). Unlike the grid and lane edits they do not change
// a product after the run: they are an input of the pipeline's pose-graph step, which the
// session gets through Session::set_input(kPoseGraphEditsInput, ...) before it runs (the GUI
// and `agrimap-cli run` alike, pose_graph_edits_product()). The edit names the product it
// corrects, the step's PoseGraph2D ("loop_closures"); checking it against that product after
// the run tells whether both of its poses were found.
//   {"kind": "add_constraint", "product": "loop_closures", "node_stamp": 12.5,
//    "submap_stamp": 3.25, "guess": [x, y, yaw], "refine": true}   (guess T_submap_node, rad)
//   {"kind": "remove_constraint", "product": "loop_closures", "node_stamp": 12.5,
//    "submap_stamp": 3.25}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "edit/apply_edits.h"
#include "edit/json_reader.h"
#include "model/pose_graph_2d.h"
#include "pipeline/product.h"

namespace agrimap::edit {

const char* constraint_kind_name(const PoseConstraintEdit& e);  // "add_constraint", ...

// The constraint edits among `edits` as the step's input, under a key from their text; an
// empty product when there are none (Session::set_input then removes the input).
pipeline::Product pose_graph_edits_product(const std::vector<Edit>& edits);

// Whether edit `index` finds its two poses in the PoseGraph2D product it names (after the
// run that read it): a removal also its (now rejected) loop closure.
EditOutcome check_constraint_edit(std::size_t index, const Edit& edit,
                                  const pipeline::ProductMap& products);

namespace detail {
std::optional<Expected<EditOp>> constraint_edit_from(const std::string& kind, const Reader& r);
void constraint_edit_to(const PoseConstraintEdit& e, json& j);
}  // namespace detail

}  // namespace agrimap::edit
