#include "pipelines.h"

#include "config.h"
#include "gicp_odometry.h"

namespace agrimap::lidar_odometry {

using pipeline::Context;
using pipeline::InputSpec;
using pipeline::PipelineBuilder;
using pipeline::StepDef;
using pipeline::StepIO;

namespace {

// The sweep's points kept for the map: LOAM's less-sharp and less-flat features.
XyzCloudPtr feature_cloud(const LoamFeatures& f) {
  auto c = std::make_shared<XyzCloud>();
  if (f.less_sharp) *c += *f.less_sharp;
  if (f.less_flat) *c += *f.less_flat;
  return c;
}

Status run_downsample(const FilterOptions& o, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  XyzCloud kept = in.cloud ? finite_in_range(*in.cloud, o.range_min, o.range_max) : XyzCloud{};
  if (o.remove_ground) {
    const std::size_t before = kept.size();
    kept = above_ground(kept, o.sensor, o.ground_height);
    ctx.metric("ground_removed", static_cast<double>(before - kept.size()));
    ctx.info(ground_cut_message(before - kept.size(), before, o.ground_height));
  }
  if (in.cloud && kept.size() < in.cloud->size()) {
    ctx.metric("points_removed", static_cast<double>(in.cloud->size() - kept.size()));
  }
  io.output("scan", XyzCloudPtr(std::make_shared<XyzCloud>(voxel_downsample(kept, o.voxel_size))));
  return {};
}

Status run_gicp(const GicpOptions& o, StepIO& io, Context& ctx) {
  const auto& scan = io.require<XyzCloudPtr>("scan");
  const auto* prev = io.state<GicpStatePtr>("gicp_state");
  const auto* track = io.state<TrackPtr>("track");
  GicpUpdate up = gicp_odometry_step(prev ? *prev : nullptr, scan, o);
  if (!up.warning.empty()) ctx.warn(up.warning);
  if (up.matched && !up.match.converged) ctx.debug("GICP stopped at its iteration limit");
  const auto& s = *up.state;
  io.output("pose", Pose3{io.stamp(), s.T_odom_lidar});
  io.output("track", append(track ? *track : nullptr, io.stamp(), s.T_odom_lidar, scan));
  io.output("gicp_state", GicpStatePtr(up.state));
  return {};
}

// The features' warning is reported once, by the odometry that falls back to its prior.
Status run_features(const FeatureOptions& o, StepIO& io, Context& ctx) {
  LoamFeatures f = extract_features(io.require<PointCloudFrame>("cloud"), o);
  if (o.remove_ground && f.in_range > 0) {
    ctx.metric("ground_removed", static_cast<double>(f.ground_removed));
    ctx.info(ground_cut_message(f.ground_removed, f.in_range, o.ground_height));
  }
  io.output("features", std::move(f));
  return {};
}

Status run_scan_to_scan(const ScanToScanOptions& o, StepIO& io, Context& ctx) {
  const auto& f = io.require<LoamFeatures>("features");
  const auto* prev = io.state<ScanToScanStatePtr>("odom_state");
  ScanToScanStatePtr next;
  const OdometryUpdate up = scan_to_scan(prev ? *prev : nullptr, f, o, &next);
  if (!up.warning.empty()) ctx.warn(up.warning);
  io.output("odom_pose", Pose3{io.stamp(), up.T});
  io.output("odom_state", std::move(next));
  return {};
}

Status run_mapping(const MappingOptions& o, StepIO& io, Context& ctx) {
  const auto& f = io.require<LoamFeatures>("features");
  const auto& odom = io.require<Pose3>("odom_pose");
  const auto* prev = io.state<MappingStatePtr>("map_state");
  const auto* track = io.state<TrackPtr>("track");
  MappingStatePtr next;
  const OdometryUpdate up = map_sweep(prev ? *prev : nullptr, f, odom.T_world_body, o, &next);
  if (!up.warning.empty()) ctx.warn(up.warning);
  io.output("pose", Pose3{io.stamp(), up.T});
  io.output("track", append(track ? *track : nullptr, io.stamp(), up.T, feature_cloud(f)));
  io.output("map_state", std::move(next));
  return {};
}

Status run_trajectory(const TrajectoryOptions& o, StepIO& io, Context& ctx) {
  const auto& track = io.require<TrackPtr>("track");
  if (!track) return Error{"the odometry produced no track"};
  Trajectory t = base_trajectory(*track, o);
  ctx.info(std::to_string(t.size()) + " poses, path " + std::to_string(t.path_length()) + " m");
  io.output("trajectory", std::move(t));
  return {};
}

Status run_map(const MapOptions& o, StepIO& io, Context&) {
  const auto& track = io.require<TrackPtr>("track");
  if (!track) return Error{"the odometry produced no track"};
  io.output("map", map_cloud(*track, o));
  return {};
}

void add_cloud_input(PipelineBuilder<Config>& b) {
  b.input(InputSpec::stream("cloud", "PointCloud2")
              .describe("The LiDAR sweeps (x y z, LOAM also needs ring), LiDAR frame."));
}

void add_outputs(PipelineBuilder<Config>& b) {
  b.step(StepDef::batch("trajectory", "Trajectory")
             .reads({"track"})
             .writes({"trajectory"})
             .describe("LiDAR poses turned into base_link poses by the LiDAR mounting."),
         run_trajectory, &Config::trajectory);
  b.step(StepDef::batch("map", "Map cloud")
             .reads({"track"})
             .writes({"map"})
             .describe("Every sweep's kept points in the map frame, one centroid per voxel."),
         run_map, &Config::map);
  b.exports({"trajectory", "map"});  // TUM + CSV + GeoJSON; PCD + PLY
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_gicp_pipeline() {
  PipelineBuilder<Config> b("gicp_odometry", "GICP odometry", param_table());
  b.description(
      "Frame-to-frame Generalized ICP (Segal et al. 2009) with a constant-velocity prior: the "
      "maize paper's GICP baseline.");
  add_cloud_input(b);
  b.step(StepDef::per_frame("downsample", "Downsample")
             .reads({"cloud"})
             .writes({"scan"})
             .describe("Finite points in the range band, one centroid per voxel."),
         run_downsample, &Config::filter);
  b.step(StepDef::per_frame("gicp", "GICP")
             .reads({"scan"})
             .writes({"gicp_state", "pose", "track"})
             .keeps_state()
             .describe("Aligns the sweep to the previous one, starting from the last motion."),
         run_gicp, &Config::gicp);
  add_outputs(b);
  return b.build();
}

std::shared_ptr<const pipeline::PipelineDef> make_loam_pipeline() {
  PipelineBuilder<Config> b("loam", "LOAM", param_table());
  b.description(
      "A-LOAM-style LiDAR odometry and mapping (Zhang & Singh 2014): curvature edge and planar "
      "features per ring, scan-to-scan odometry, scan-to-map refinement: the maize paper's LOAM "
      "baseline.");
  add_cloud_input(b);
  b.step(StepDef::per_frame("features", "Features")
             .reads({"cloud"})
             .writes({"features"})
             .describe("Edge and planar points per ring sector (LOAM eq. 1)."),
         run_features, &Config::features);
  b.step(StepDef::per_frame("scan_to_scan", "Scan-to-scan odometry")
             .reads({"features"})
             .writes({"odom_state", "odom_pose"})
             .keeps_state()
             .describe("Point-to-line and point-to-plane matching against the last sweep."),
         run_scan_to_scan, &Config::scan_to_scan);
  b.step(StepDef::per_frame("mapping", "Scan-to-map mapping")
             .reads({"features", "odom_pose"})
             .writes({"map_state", "pose", "track"})
             .keeps_state()
             .describe("Refines the pose against a local map of the last sweeps' features."),
         run_mapping, &Config::mapping);
  add_outputs(b);
  return b.build();
}

}  // namespace agrimap::lidar_odometry
