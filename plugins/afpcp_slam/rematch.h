// Re-matching doubtful nodes (issue 21). A wrong local match leaves its node where the match
// put it: its only constraints are to the submaps it was inserted into, at that pose, and
// those submaps hold its scan there too, so neither the graph nor a search against them can
// tell. Its neighbours, when local SLAM found its way back after it, can: their scans at
// their optimised poses make a small map without the doubtful scan, and a confident match of
// the doubtful scan on it replaces the node's local constraints.
#pragma once

#include "pose_graph.h"

namespace agrimap::afpcp {

// Re-matches every doubtful node of `state` (o.doubt) whose result is not doubtful itself
// and scores higher than the node's current pose; updates graph.node_poses and the node's
// intra-submap constraints. Returns how many nodes changed.
int rematch_doubtful_nodes(const LocalSlamState& state, const GlobalSlamOptions& o,
                           PoseGraphResult& graph);

}  // namespace agrimap::afpcp
