#include "pipelines.h"

#include <cmath>
#include <cstdio>

#include "cloud_stages.h"
#include "degeneracy.h"
#include "deskew.h"
#include "manual_closure.h"
#include "model/cloud.h"
#include "model/laser_scan.h"
#include "model/planar_cloud.h"
#include "quality_report.h"

namespace agrimap::afpcp {

using pipeline::Context;
using pipeline::InputSpec;
using pipeline::PipelineBuilder;
using pipeline::ProductList;
using pipeline::StepDef;
using pipeline::StepIO;

namespace {

// Odometry messages of the windowed `odom` input (none when the input is absent).
OdometryTrack odometry_of(const StepIO& io) {
  std::vector<Odometry> msgs;
  if (const auto* list = io.input<ProductList>("odom")) {
    for (const auto& p : list->items) {
      if (const auto* o = p.get<Odometry>()) msgs.push_back(*o);
    }
  } else if (const auto* o = io.input<Odometry>("odom")) {
    msgs.push_back(*o);
  }
  return OdometryTrack(std::move(msgs));
}

// ROI and deskew keep the input order and drop points only (deskew drops none): with the
// same count the per-point vectors still match, otherwise they are cleared, as the SLAM uses
// neither colour nor ground truth and the ROI does not say which points it kept.
PointCloudFrame with_cloud(const PointCloudFrame& in, Cloud cloud, const std::string& frame) {
  PointCloudFrame out = in;
  out.frame_id = frame;
  const bool same_points = cloud.size() == in.cloud->size();
  auto keep_if_matching = [&](auto& v) {
    if (!same_points || v.size() != cloud.size()) v.clear();
  };
  keep_if_matching(out.labels);
  keep_if_matching(out.instances);
  keep_if_matching(out.rgb);
  out.cloud = std::make_shared<const Cloud>(std::move(cloud));
  return out;
}

Status run_roi(const RoiOptions& o, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  RoiResult r = apply_roi(*in.cloud, o);
  if (o.rings == RingSelection::kHorizontal && r.ring < 0) {
    ctx.warn("no ring found for the horizontal slice");
  }
  if (r.cloud.empty() && !in.cloud->empty()) ctx.warn("the ROI contains no points");
  io.output("roi_cloud", with_cloud(in, std::move(r.cloud), "base_link"));
  return {};
}

Status run_deskew(const DeskewOptions& o, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("roi_cloud");
  if (!o.enabled) {
    io.output("deskewed", in);
    return {};
  }
  if (!in.has_field("time")) {
    ctx.warn("the cloud has no per-point time field: deskew skipped");
    io.output("deskewed", in);
    return {};
  }
  DeskewResult r = deskew_cloud(*in.cloud, in.stamp, o.scan_time, odometry_of(io));
  if (!r.warning.empty()) ctx.warn(r.warning);
  io.output("deskewed", with_cloud(in, std::move(r.cloud), "base_link"));
  return {};
}

Status run_projection(const ProjectionOptions& o, StepIO& io, Context&) {
  const auto& in = io.require<PointCloudFrame>("deskewed");
  LaserScan scan =
      project_to_scan(*in.cloud, o.angular_bins, o.range_min, o.range_max, in.stamp, "base_link");
  scan.scan_time = o.scan_time;
  io.output("scan", std::move(scan));
  return {};
}

// The second hypothesis of a doubtful match (branch_frames): when it starts and which one won.
void log_branch(const LocalSlamUpdate& up, Context& ctx) {
  char b[240];
  if (up.branch == BranchEvent::kStarted) {
    std::snprintf(b, sizeof b,
                  "doubtful match (margin %.3f, %.0f %% of the beams through walls): its "
                  "runner-up pose is followed as well",
                  up.quality.margin, 100.0 * up.quality.conflict_share);
    ctx.info(b);
  } else if (up.branch == BranchEvent::kTookRunnerUp || up.branch == BranchEvent::kKeptFirst) {
    const LocalSlamBranch& d = up.decided;
    const bool took = up.branch == BranchEvent::kTookRunnerUp;
    std::snprintf(b, sizeof b,
                  "the runner-up pose of frame %d scored %.3f against %.3f over the %d frames "
                  "after it: %s",
                  d.frame, d.other_score, d.kept_score, d.compared,
                  took ? "local SLAM goes on from it (the frames since are replaced)"
                       : "the first match is kept");
    if (took) {
      ctx.warn(b);
    } else {
      ctx.info(b);
    }
  }
}

Status run_local_slam(const LocalSlamOptions& o, StepIO& io, Context& ctx) {
  const auto& scan = io.require<LaserScan>("scan");
  const auto* prev = io.state<LocalSlamStatePtr>("local_state");
  LocalSlamUpdate up = add_scan(prev ? *prev : nullptr, scan, odometry_of(io), o);
  if (up.matched && !up.match.converged && up.match.iterations >= o.ceres.max_iterations) {
    ctx.debug("Ceres scan matcher stopped at its iteration limit");
  }
  if (up.conflict_replaced) {
    ctx.info("beam-conflict check: the first match sent " +
             std::to_string(static_cast<int>(std::lround(100.0 * up.conflict_share))) +
             " % of the scan's beams through walls; another pose kept");
  }
  if (up.planted) {
    ctx.warn("planted failure: this frame's match moved by " + std::to_string(o.plant.distance) +
             " m and " + std::to_string(o.plant.angle / kDegree) + " deg (plant_failure_scan)");
  }
  log_branch(up, ctx);
  if (up.kept_out) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "scan at %.3f s: doubtful match scoring %.3f, under %.2f of the last nodes' "
                  "median %.3f: the scan is kept out of the submaps (its pose stays)",
                  scan.stamp, up.quality.score, o.keep_out_score, up.recent_median);
    ctx.warn(b);
  }
  if (up.matched && up.match.score < 0.2) {
    ctx.warn("weak scan match (score " + std::to_string(up.match.score) + ")");
  }
  io.output("pose", Pose3{scan.stamp, to_isometry(up.pose)});
  PointCloudFrame f = planar_cloud(up.returns_local, Pose2{}, scan.stamp, "map");
  io.output("scan_map", std::move(f));
  const auto& st = *up.state;
  const int shown = st.active.empty() ? static_cast<int>(st.submaps.size()) - 1 : st.active.front();
  io.output("submap", shown >= 0
                          ? st.submaps[static_cast<std::size_t>(shown)]->grid.to_occupancy_grid(
                                "map", scan.stamp)
                          : OccupancyGrid{});
  io.output("local_state", LocalSlamStatePtr(up.state));
  return {};
}

// The operator's corrections in the Log: each manual closure with its score, the rejected
// closures, and every correction that found no pose (reported, never dropped).
void log_pose_graph_edits(const LocalSlamState& state, const PoseGraphResult& g, Context& ctx) {
  const auto say = [&](const char* what, const Constraint& c, const char* tail) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "%s loop closure: the node at %.3f s onto the submap of %.3f s, "
                  "score %.3f%s",
                  what, state.nodes[static_cast<std::size_t>(c.node)].stamp,
                  submap_stamp(state, c.submap), c.score, tail);
    ctx.info(b);
  };
  for (const auto& c : g.constraints) {
    if (c.manual) say("manual", c, "");
  }
  for (const auto& c : g.rejected) say("rejected", c, ", left out");
  for (const auto& p : g.edit_problems) ctx.warn(p);
  if (g.manual_closures > 0 || !g.rejected.empty()) {
    ctx.metric("manual_loop_closures", g.manual_closures);
    ctx.metric("rejected_loop_closures", static_cast<double>(g.rejected.size()));
  }
}

Status run_global_slam(const GlobalSlamOptions& o, StepIO& io, Context& ctx) {
  const auto& state = io.require<LocalSlamStatePtr>("local_state");
  if (!state) return Error{"local SLAM produced no state"};
  PoseGraphResult g =
      optimize_pose_graph(*state, o, ctx, io.input<PoseGraphEdits>(kPoseGraphEditsInput));
  for (const auto& w : g.warnings) ctx.warn(w);
  log_pose_graph_edits(*state, g, ctx);
  ctx.info(std::to_string(state->nodes.size()) + " nodes, " +
           std::to_string(state->submaps.size()) + " submaps, " + std::to_string(g.loop_closures) +
           " loop closures");
  std::vector<double> shares;
  double share_sum = 0.0;
  for (const auto& n : state->nodes) {
    shares.push_back(scan_degeneracy(n.range_data->returns).weak_share);
    share_sum += shares.back();
  }
  if (const std::string w = degeneracy_warning(shares); !w.empty()) ctx.warn(w);
  ctx.metric("nodes", static_cast<double>(state->nodes.size()));
  ctx.metric("submaps", static_cast<double>(state->submaps.size()));
  ctx.metric("loop_closures", g.loop_closures);
  int kept_out = 0;
  for (const auto& n : state->nodes) kept_out += n.kept_out ? 1 : 0;
  if (kept_out > 0) ctx.metric("kept_out_nodes", kept_out);
  if (state->branches_followed > 0) {
    ctx.metric("runner_ups_followed", state->branches_followed);
    ctx.metric("runner_ups_taken", state->branches_taken);
  }
  if (o.rematch_doubtful) {
    ctx.info(std::to_string(g.rematched) + " doubtful nodes matched again and moved");
    ctx.metric("rematched_nodes", g.rematched);
  }
  ctx.metric("optimiser_converged", g.converged ? 1.0 : 0.0);
  ctx.metric("mean_weak_scan_share", shares.empty() ? 0.0 : share_sum / shares.size());
  io.output("match_quality", report_match_quality(*state, g, o.doubt, ctx));
  io.output("trajectory", assemble_trajectory(*state, g));
  io.output("loop_closures", graph_view(state, g, o));
  io.output("pose_graph", std::move(g));
  return {};
}

Status run_map(const MapOptions& o, StepIO& io, Context& ctx) {
  const auto& state = io.require<LocalSlamStatePtr>("local_state");
  const auto& graph = io.require<PoseGraphResult>("pose_graph");
  const auto& trajectory = io.require<Trajectory>("trajectory");
  OccupancyGrid map = assemble_map(*state, graph, o, ctx);
  char path[32];
  std::snprintf(path, sizeof path, "%.2f", trajectory.path_length());
  ctx.info(std::to_string(state->frames.size()) + " frames, " +
           std::to_string(graph.loop_closures) + " loop closures, optimiser " +
           (graph.converged ? "converged" : "did not converge") + ", path " + path + " m");
  io.output("map", std::move(map));
  return {};
}

const char* kLocalHelp =
    "Cartographer-style local SLAM: correlative + Ceres scan-to-submap matching, odometry "
    "prediction, motion filter, two active probability-grid submaps.";
const char* kGlobalHelp =
    "Pose graph over submaps and nodes, branch-and-bound loop closure, sparse pose adjustment "
    "(Ceres, Huber loss).";

// `quality_csv`: the scan pipeline also exports match_quality.csv (the cloud pipelines' outputs
// stay as they were: trajectory and map).
void add_slam_steps(PipelineBuilder<Config>& b, bool quality_csv = false) {
  b.step(StepDef::per_frame("local_slam", "Local SLAM")
             .reads({"scan", "odom"})
             .writes({"local_state", "pose", "scan_map", "submap"})
             .keeps_state()
             .describe(kLocalHelp),
         run_local_slam, &Config::local);
  b.step(StepDef::batch("global_slam", "Global SLAM")
             .reads({"local_state", kPoseGraphEditsInput})
             .writes({"pose_graph", "trajectory", "match_quality", "loop_closures"})
             .describe(kGlobalHelp),
         run_global_slam, &Config::global);
  b.step(StepDef::batch("map", "Map")
             .reads({"local_state", "pose_graph", "trajectory"})
             .writes({"map"})
             .describe("The optimised occupancy grid."),
         run_map, &Config::map);
  // TUM + CSV; PGM + Nav2 YAML + GeoTIFF; match_quality.csv
  if (quality_csv) {
    b.exports({"trajectory", "map", "match_quality"});
  } else {
    b.exports({"trajectory", "map"});
  }
}

InputSpec odometry_input() {
  return InputSpec::stream("odom", "Odometry")
      .window(0.1, 0.25)
      .describe("Wheel odometry (odom -> base_link): the motion prior, and the deskew poses.");
}

std::shared_ptr<const pipeline::PipelineDef> make_cloud_pipeline(Variant v) {
  const bool afpcp = v == Variant::kAfpcp;
  PipelineBuilder<Config> b(afpcp ? "afpcp" : "cartographer2d",
                            afpcp ? "AF-PCP SLAM" : "Cartographer 2D (control group)",
                            param_table(v));
  b.description(afpcp ? "The afpcp greenhouse paper's SLAM: height-band ROI, odometry deskew and "
                        "adaptive vertical projection of a multi-ring cloud, then "
                        "Cartographer-style local and global SLAM."
                      : "The paper's control group: the same SLAM on the single horizontal ring "
                        "of the cloud, no height band, no deskew.");
  b.input(InputSpec::stream("cloud", "PointCloud2")
              .describe("The multi-ring LiDAR sweeps (x y z intensity ring time)."));
  b.input(odometry_input());
  b.step(StepDef::per_frame("roi", "ROI filter")
             .reads({"cloud"})
             .writes({"roi_cloud"})
             .describe(
                 "Range and height limits in the base frame; optionally only the horizontal ring."),
         run_roi, &Config::roi);
  b.step(StepDef::per_frame("deskew", "Motion deskew")
             .reads({"roi_cloud", "odom"})
             .writes({"deskewed"})
             .describe("Formulas 5-6b: points into the base frame at the sweep start."),
         run_deskew, &Config::deskew);
  b.step(StepDef::per_frame("projection", "Vertical projection")
             .reads({"deskewed"})
             .writes({"scan"})
             .describe("Formulas 1-4: minimum horizontal range per angular bin."),
         run_projection, &Config::projection);
  add_slam_steps(b);
  return b.build();
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_afpcp_pipeline() {
  return make_cloud_pipeline(Variant::kAfpcp);
}
std::shared_ptr<const pipeline::PipelineDef> make_cartographer2d_pipeline() {
  return make_cloud_pipeline(Variant::kControlGroup);
}

std::shared_ptr<const pipeline::PipelineDef> make_scan_pipeline() {
  PipelineBuilder<Config> b("cartographer2d_scan", "Cartographer 2D (laser scans)",
                            param_table(Variant::kControlGroup));
  b.description(
      "Local and global SLAM of AF-PCP / Cartographer 2D on a planar LaserScan stream; "
      "odometry is used when the recording has it.");
  b.input(InputSpec::stream("scan", "LaserScan").describe("The planar laser scans."));
  b.input(odometry_input().may_be_absent());
  add_slam_steps(b, true);
  return b.build();
}

}  // namespace agrimap::afpcp
