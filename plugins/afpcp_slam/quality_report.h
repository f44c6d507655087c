// What global SLAM tells an operator about local SLAM's matches (issue 21): each node's
// match quality as a CSV product (match_quality.csv: node, stamp [s], optimised x y [m] yaw
// [rad], score, runner-up, margin, beam-conflict share, doubtful), the doubtful stretches as
// warnings of the Log and report.json, and their counts as report metrics.
#pragma once

#include "local_slam.h"
#include "match_quality.h"
#include "pipeline/context.h"
#include "pipeline/exportable.h"
#include "pose_graph.h"

namespace agrimap::afpcp {

// Warns once per doubtful stretch (the first 20, then how many more), adds the metrics
// doubtful_nodes, doubtful_stretches and min_margin, and returns the CSV product.
pipeline::ExportablePtr report_match_quality(const LocalSlamState& state,
                                             const PoseGraphResult& graph,
                                             const DoubtOptions& doubt, pipeline::Context& ctx);

}  // namespace agrimap::afpcp
