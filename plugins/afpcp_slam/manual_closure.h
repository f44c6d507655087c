// Operator corrections of the pose graph (issue 19): a manual loop closure is the operator's
// rough placement of a node's scan over a submap, refined by the same branch-and-bound and
// Ceres matchers that find the automatic closures (in a window around the guess), and kept
// as an unrobustified constraint (the operator accepted it); a rejected automatic closure is
// matched as before but left out of the graph. Both name their poses by stamp
// (model/pose_graph_2d.h). The same function serves the run and the workbench's preview
// (GraphMatcher), so what the operator accepted is what a headless replay computes.
#pragma once

#include <memory>
#include <set>
#include <utility>

#include "model/pose_graph_2d.h"
#include "pose_graph.h"

namespace agrimap::afpcp {

// Index of the node / submap (by its first node's stamp) with `stamp`, -1 when none.
int node_at_stamp(const LocalSlamState& state, double stamp);
int submap_at_stamp(const LocalSlamState& state, double stamp);
double submap_stamp(const LocalSlamState& state, int submap);  // its first node's

// The node's scan matched onto the submap from `guess` (T_submap_node): a loop constraint
// marked manual, with the matcher's score. Errors name a stamp that matches nothing.
Expected<Constraint> match_manual_closure(const LocalSlamState& state, const GlobalSlamOptions& o,
                                          const PoseConstraintEdit& edit);

// The corrections resolved against one run: manual closures to add, (submap, node) pairs of
// automatic closures to leave out, and what found no pose ("manual closure 2: no node at
// 12.5 s").
struct ResolvedEdits {
  std::vector<Constraint> manual;
  std::set<std::pair<int, int>> rejected;
  std::vector<std::string> problems;
};
ResolvedEdits resolve_pose_graph_edits(const LocalSlamState& state, const GlobalSlamOptions& o,
                                       const PoseGraphEdits& edits);

// The graph as the workbench draws it, with a matcher for previews.
PoseGraph2D graph_view(const std::shared_ptr<const LocalSlamState>& state,
                       const PoseGraphResult& graph, const GlobalSlamOptions& o);

}  // namespace agrimap::afpcp
