#include "pipelines.h"

#include <cmath>
#include <cstdio>

#include "cloud_stages.h"
#include "degeneracy.h"
#include "deskew.h"
#include "model/cloud.h"
#include "model/laser_scan.h"

namespace agrimap::afpcp {

using pipeline::Context;
using pipeline::InputSpec;
using pipeline::PipelineBuilder;
using pipeline::ProductList;
using pipeline::StepDef;
using pipeline::StepIO;
using pipeline::StepKind;

namespace {

constexpr double kDegree = M_PI / 180.0;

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

std::string run_roi(const Config& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  RoiOptions o{c.sensor_height,
               c.height_filter,
               c.min_height,
               c.max_height,
               c.range_min,
               c.range_max,
               c.ring_selection == "horizontal"};
  RoiResult r = apply_roi(*in.cloud, o);
  if (o.horizontal_ring_only && r.ring < 0) ctx.warn("no ring found for the horizontal slice");
  if (r.cloud.empty() && !in.cloud->empty()) ctx.warn("the ROI contains no points");
  io.output("roi_cloud", with_cloud(in, std::move(r.cloud), "base_link"));
  return {};
}

std::string run_deskew(const Config& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("roi_cloud");
  if (!c.deskew) {
    io.output("deskewed", in);
    return {};
  }
  if (!in.has_field("time")) {
    ctx.warn("the cloud has no per-point time field: deskew skipped");
    io.output("deskewed", in);
    return {};
  }
  DeskewResult r = deskew_cloud(*in.cloud, in.stamp, c.scan_time, odometry_of(io));
  if (!r.warning.empty()) ctx.warn(r.warning);
  io.output("deskewed", with_cloud(in, std::move(r.cloud), "base_link"));
  return {};
}

std::string run_projection(const Config& c, StepIO& io, Context&) {
  const auto& in = io.require<PointCloudFrame>("deskewed");
  LaserScan scan =
      project_to_scan(*in.cloud, c.angular_bins, c.range_min, c.range_max, in.stamp, "base_link");
  scan.scan_time = c.scan_time;
  io.output("scan", std::move(scan));
  return {};
}

std::string run_local_slam(const Config& c, StepIO& io, Context& ctx) {
  const auto& scan = io.require<LaserScan>("scan");
  const auto* prev = io.state<LocalSlamStatePtr>("local_state");
  LocalSlamUpdate up = add_scan(prev ? *prev : nullptr, scan, odometry_of(io), local_options(c));
  if (up.matched && !up.match.converged && up.match.iterations >= c.ceres_iterations) {
    ctx.debug("Ceres scan matcher stopped at its iteration limit");
  }
  if (up.conflict_replaced) {
    ctx.info("beam-conflict check: the first match sent " +
             std::to_string(static_cast<int>(std::lround(100.0 * up.conflict_share))) +
             " % of the scan's beams through walls; another pose kept");
  }
  if (up.matched && up.match.score < 0.2) {
    ctx.warn("weak scan match (score " + std::to_string(up.match.score) + ")");
  }
  io.output("pose", Pose3{scan.stamp, to_isometry(up.pose)});
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : up.returns_local) {
    PointXYZIRT q{};
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = 0.0f;
    cloud->push_back(q);
  }
  PointCloudFrame f;
  f.stamp = scan.stamp;
  f.frame_id = "map";
  f.cloud = cloud;
  f.fields = {"x", "y", "z"};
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

std::string run_global_slam(const Config& c, StepIO& io, Context& ctx) {
  const auto& state = io.require<LocalSlamStatePtr>("local_state");
  if (!state) return "local SLAM produced no state";
  PoseGraphResult g = optimize_pose_graph(*state, global_options(c), ctx);
  for (const auto& w : g.warnings) ctx.warn(w);
  ctx.info(std::to_string(state->nodes.size()) + " nodes, " +
           std::to_string(state->submaps.size()) + " submaps, " + std::to_string(g.loop_closures) +
           " loop closures");
  std::vector<double> shares;
  for (const auto& n : state->nodes) {
    shares.push_back(scan_degeneracy(n.range_data->returns).weak_share);
  }
  if (const std::string w = degeneracy_warning(shares); !w.empty()) ctx.warn(w);
  io.output("trajectory", assemble_trajectory(*state, g));
  io.output("pose_graph", std::move(g));
  return {};
}

std::string run_map(const Config& c, StepIO& io, Context& ctx) {
  const auto& state = io.require<LocalSlamStatePtr>("local_state");
  const auto& graph = io.require<PoseGraphResult>("pose_graph");
  const auto& trajectory = io.require<Trajectory>("trajectory");
  OccupancyGrid map = assemble_map(*state, graph, c.map_resolution, c.map_hit_probability,
                                   c.map_miss_probability, ctx);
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

void add_slam_steps(PipelineBuilder<Config>& b) {
  b.step({"local_slam",
          "Local SLAM",
          1,
          StepKind::kPerFrame,
          {"scan", "odom"},
          {"local_state", "pose", "scan_map", "submap"},
          true,
          kLocalHelp},
         run_local_slam);
  b.step({"global_slam",
          "Global SLAM",
          1,
          StepKind::kBatch,
          {"local_state"},
          {"pose_graph", "trajectory"},
          false,
          kGlobalHelp},
         run_global_slam);
  b.step({"map",
          "Map",
          1,
          StepKind::kBatch,
          {"local_state", "pose_graph", "trajectory"},
          {"map"},
          false,
          "The optimised occupancy grid."},
         run_map);
  b.exports({"trajectory", "map"});  // TUM + CSV; PGM + Nav2 YAML + GeoTIFF
}

InputSpec odometry_input(bool optional) {
  return {"odom",   "Odometry",
          optional, "Wheel odometry (odom -> base_link): the motion prior, and the deskew poses.",
          true,     0.1,
          0.25};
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
  b.input(
      {"cloud", "PointCloud2", false, "The multi-ring LiDAR sweeps (x y z intensity ring time)."});
  b.input(odometry_input(false));
  b.step({"roi",
          "ROI filter",
          1,
          StepKind::kPerFrame,
          {"cloud"},
          {"roi_cloud"},
          false,
          "Range and height limits in the base frame; optionally only the horizontal ring."},
         run_roi);
  b.step({"deskew",
          "Motion deskew",
          1,
          StepKind::kPerFrame,
          {"roi_cloud", "odom"},
          {"deskewed"},
          false,
          "Formulas 5-6b: points into the base frame at the sweep start."},
         run_deskew);
  b.step({"projection",
          "Vertical projection",
          1,
          StepKind::kPerFrame,
          {"deskewed"},
          {"scan"},
          false,
          "Formulas 1-4: minimum horizontal range per angular bin."},
         run_projection);
  add_slam_steps(b);
  return b.build();
}

}  // namespace

pipeline::ParamValues scan_only_keyframe_params(double range_max, double sigma,
                                                double angular_window) {
  return {{"use_odometry", false},
          {"csm_branch_and_bound", true},
          {"match_score", std::string("likelihood")},
          {"likelihood_sigma", sigma},
          {"csm_conflict_share", 0.4},
          {"csm_linear_window", 1.5},
          {"csm_angular_window", angular_window},
          {"range_max", range_max},
          {"scans_per_submap", 20},
          {"loop_rounds", 5},
          {"loop_linear_window", 4.0},
          {"loop_angular_window", 30.0},
          {"loop_max_distance", 15.0},
          {"loop_huber_scale", 3.0}};
}

LocalSlamOptions local_options(const Config& c) {
  LocalSlamOptions o;
  o.resolution = c.resolution;
  o.voxel_size = c.voxel_size;
  o.range_min = c.range_min;
  o.range_max = c.range_max;
  o.missing_data_ray_length = c.missing_data_ray_length;
  o.hit_probability = c.hit_probability;
  o.miss_probability = c.miss_probability;
  o.scans_per_submap = c.scans_per_submap;
  o.use_odometry = c.use_odometry;
  o.online_correlative = c.online_correlative;
  o.correlative_branch_and_bound = c.csm_branch_and_bound;
  o.likelihood_field = c.match_score == "likelihood";
  o.likelihood_sigma = c.likelihood_sigma;
  o.likelihood_unknown = c.likelihood_unknown;
  o.conflict_share = c.csm_conflict_share;
  o.conflict_alternatives = c.csm_conflict_alternatives;
  o.correlative = {c.csm_linear_window, c.csm_angular_window * kDegree, c.csm_translation_cost,
                   c.csm_rotation_cost};
  o.ceres = {c.ceres_occupied_weight, c.ceres_translation_weight, c.ceres_rotation_weight,
             c.ceres_iterations};
  o.motion_filter_distance = c.motion_filter_distance;
  o.motion_filter_angle = c.motion_filter_angle * kDegree;
  o.motion_filter_time = c.motion_filter_time;
  return o;
}

GlobalSlamOptions global_options(const Config& c) {
  GlobalSlamOptions o;
  o.loop_closure = c.loop_closure;
  o.search = {c.loop_linear_window, c.loop_angular_window * kDegree, c.loop_min_score};
  o.refine = {c.ceres_occupied_weight, 0.0, 0.0, c.ceres_iterations};
  o.max_distance = c.loop_max_distance;
  o.branch_depth = c.loop_branch_depth;
  o.node_stride = c.loop_node_stride;
  o.rounds = c.loop_rounds;
  o.translation_weight = c.constraint_translation_weight;
  o.rotation_weight = c.constraint_rotation_weight;
  o.huber_scale = c.loop_huber_scale;
  o.iterations = c.optimization_iterations;
  return o;
}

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
  b.input({"scan", "LaserScan", false, "The planar laser scans."});
  b.input(odometry_input(true));
  add_slam_steps(b);
  return b.build();
}

}  // namespace agrimap::afpcp
