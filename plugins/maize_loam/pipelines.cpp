#include "pipelines.h"

#include <cmath>
#include <map>

#include "deskew.h"
#include "eval/ground_filter.h"
#include "map_products.h"
#include "model/cloud.h"
#include "model/odometry.h"
#include "model/trajectory.h"

namespace agrimap::maize {

using pipeline::Context;
using pipeline::InputSpec;
using pipeline::PipelineBuilder;
using pipeline::StepDef;
using pipeline::StepIO;

namespace {

PointCloudFrame with_cloud(const PointCloudFrame& in, Cloud cloud) {
  PointCloudFrame f;
  f.stamp = in.stamp;
  f.frame_id = "level";
  f.fields = {"x", "y", "z", "intensity", "ring", "time"};
  f.cloud = std::make_shared<const Cloud>(std::move(cloud));
  return f;
}

// The points of `f` whose flag equals `want`.
PointCloudFrame select(const PointCloudFrame& f, const std::vector<std::uint8_t>& flag, int want) {
  pcl::Indices idx;
  for (std::size_t i = 0; i < flag.size(); ++i) {
    if (flag[i] == want) idx.push_back(static_cast<int>(i));
  }
  return subset_points(f, idx);
}

Eigen::Isometry3d base_from_level(double h) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = h;
  return T;
}

Status run_ground(const GroundOptions& o, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  const Cloud empty;
  const Cloud& sensor = in.cloud ? *in.cloud : empty;
  if (sensor.empty()) ctx.warn("empty sweep: odometry keeps the motion prior");
  if (!sensor.empty() && (!in.has_field("ring") || !in.has_field("time"))) {
    ctx.warn(
        "the sweep has no ring/time fields: slices come from the beam geometry and no "
        "deskew is done, so neither is needed");
  }
  std::vector<int> kept;
  std::size_t bad = 0;
  Cloud level = level_roi(sensor, o, &kept, &bad);
  if (bad > 0) ctx.warn(std::to_string(bad) + " non-finite points dropped");
  std::optional<WheelAt> now;  // the wheel pose at this sweep, for the next one's deskew
  if (const auto* od = io.input<Odometry>("odom")) {
    Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
    T_odom_base.linear() = od->orientation.normalized().toRotationMatrix();
    T_odom_base.translation() = od->position;
    now = WheelAt{io.stamp(), T_odom_base * base_from_level(o.sensor_height)};
    const auto* before = io.state<std::optional<WheelAt>>("wheel_at");
    if (o.deskew && before && *before && in.has_field("time")) {
      const Eigen::Isometry3d delta = (*before)->T_odom_level.inverse() * now->T_odom_level;
      const auto moved = deskew_sweep(&level, delta, now->stamp - (*before)->stamp);
      if (!moved) ctx.warn("point times are not relative to the sweep's stamp: no deskew");
      if (moved) ctx.metric("deskew_max_m", *moved);
    }
  }
  io.output("wheel_at", now);
  PointCloudFrame roi = subset_points(in, pcl::Indices(kept.begin(), kept.end()));
  roi.frame_id = "level";
  roi.cloud = std::make_shared<const Cloud>(std::move(level));
  auto g = std::make_shared<GroundResult>(filter_ground(*roi.cloud, o));
  for (const auto& w : g->warnings) ctx.warn(w);
  ctx.metric("ground_share", roi.cloud->empty() ? 0.0
                                                : static_cast<double>(std::count(
                                                      g->ground.begin(), g->ground.end(), 1)) /
                                                      static_cast<double>(roi.cloud->size()));
  // Table 3: per-point P / R / AP against the label field (1 ground), pooled over the sweeps.
  eval::GroundFilterCounts counts;
  if (const auto* before = io.state<eval::GroundFilterCounts>("ground_counts")) counts = *before;
  if (roi.labels.size() == roi.cloud->size() && !roi.labels.empty()) {
    std::vector<bool> pred(g->ground.begin(), g->ground.end()), truth;
    for (const auto l : roi.labels) truth.push_back(l == 1);
    if (eval::accumulate_ground_labels(pred, truth, &counts).ok()) {
      const auto m = eval::ground_filter_metrics(counts);
      ctx.metric("precision", m.precision);
      ctx.metric("recall", m.recall);
      ctx.metric("ap", m.ap);
    }
  }
  io.output("ground_counts", counts);
  io.output("ground_cloud", select(roi, g->ground, 1));
  io.output("crop_cloud", select(roi, g->ground, 0));
  io.output("ground", GroundPtr(g));
  io.output("roi_cloud", std::move(roi));
  return {};
}

Status run_stalks(const StalkOptions& o, StepIO& io, Context&) {
  const auto& roi = io.require<PointCloudFrame>("roi_cloud");
  const auto& g = io.require<GroundPtr>("ground");
  if (!g) return Error{"the ground step produced no result"};
  const StalkResult r = find_stalks(*roi.cloud, *g, o);
  Cloud seeds;
  for (const auto& p : r.seed_points) {
    seeds.push_back(at_position(PointXYZIRT{}, p));
  }
  io.output("seeds", with_cloud(roi, std::move(seeds)));
  auto features = std::make_shared<std::vector<StalkFeature>>();
  pcl::Indices idx;
  std::vector<std::uint32_t> inst;
  const bool labelled = roi.instances.size() == roi.cloud->size();
  for (std::size_t k = 0; k < r.stalks.size(); ++k) {
    StalkFeature f;
    f.line = r.stalks[k].line;
    std::map<std::uint32_t, int> votes;
    for (int i : r.stalks[k].points) {
      const auto& p = (*roi.cloud)[static_cast<std::size_t>(i)];
      f.points.emplace_back(p.x, p.y, p.z);
      idx.push_back(i);
      inst.push_back(static_cast<std::uint32_t>(k + 1));
      if (labelled) ++votes[roi.instances[static_cast<std::size_t>(i)]];
    }
    int best = 0;
    for (const auto& [id, n] : votes) {
      if (n > best) {
        best = n;
        f.plant = id;
      }
    }
    features->push_back(std::move(f));
  }
  PointCloudFrame stalk_points = subset_points(roi, idx);
  stalk_points.instances = std::move(inst);  // the sweep's stalk index + 1
  io.output("stalk_instances", std::move(stalk_points));
  io.output("features", FeaturesPtr(features));
  return {};
}

Sweep sweep_of(const StepIO& io) {
  Sweep s;
  s.features = *io.require<FeaturesPtr>("features");
  s.ground = io.require<GroundPtr>("ground");
  const auto& roi = io.require<PointCloudFrame>("roi_cloud");
  for (std::size_t i = 0; i < roi.cloud->size() && i < s.ground->ground.size(); ++i) {
    if (s.ground->ground[i])
      s.ground_points.emplace_back((*roi.cloud)[i].x, (*roi.cloud)[i].y, (*roi.cloud)[i].z);
  }
  return s;
}

Status run_odometry(const OdometryOptions& o, StepIO& io, Context& ctx) {
  Sweep s = sweep_of(io);
  const auto* prev_ptr = io.state<OdometryStatePtr>("odometry_state");
  const OdometryState* prev = prev_ptr ? prev_ptr->get() : nullptr;
  const Eigen::Isometry3d T_bl = base_from_level(o.sensor_height);
  std::optional<Eigen::Isometry3d> wheel;
  if (const auto* od = io.input<Odometry>("odom")) {
    wheel = Eigen::Isometry3d::Identity();
    wheel->linear() = od->orientation.normalized().toRotationMatrix();
    wheel->translation() = od->position;
    if (prev && prev->last_wheel) {
      s.odom_delta = T_bl.inverse() * prev->last_wheel->inverse() * *wheel * T_bl;
    }
  }
  OdometryUpdate up = odometry_step(prev, s, T_bl, o);
  auto st = std::make_shared<OdometryState>(*up.state);
  const auto& reg = up.registration;
  for (const auto& w : reg.warnings) ctx.debug(w);
  const std::string ended = advance(&st->prior_stretch, st->frame, io.stamp(),
                                    reg.used_prior ? reg.prior_reason : PriorReason::kNone,
                                    s.odom_delta ? "wheel odometry" : "constant velocity");
  if (!ended.empty()) ctx.warn(ended);
  st->last_wheel = wheel;
  io.output("odometry_pose", Pose3{io.stamp(), up.state->T_world_level * T_bl.inverse()});
  io.output("lines", line_samples(up.tracked, io.stamp(), "level"));
  io.output("odometry_state", OdometryStatePtr(st));
  return {};
}

Status run_mapping(const MappingOptions& o, StepIO& io, Context& ctx) {
  const Sweep s = sweep_of(io);
  const auto& odo = io.require<OdometryStatePtr>("odometry_state");
  const auto& roi = io.require<PointCloudFrame>("crop_cloud");
  const auto* prev_ptr = io.state<MapStatePtr>("map_state");
  MappingUpdate up = mapping_step(prev_ptr ? prev_ptr->get() : nullptr, s, odo->T_world_level,
                                  io.stamp(), *roi.cloud, o);
  for (const auto& w : up.registration.warnings) ctx.debug("mapping: " + w);
  io.output("pose",
            Pose3{io.stamp(), up.T_world_level * base_from_level(o.sensor_height).inverse()});
  io.output("map_state", MapStatePtr(up.state));
  return {};
}

Status run_map(const ExportOptions& o, StepIO& io, Context& ctx) {
  const auto& map = io.require<MapStatePtr>("map_state");
  const auto& odo = io.require<OdometryStatePtr>("odometry_state");
  if (!map || !odo) return Error{"no sweep was mapped"};
  Trajectory t;
  for (const auto& [stamp, T] : map->poses) {
    t.poses.push_back({stamp, T * base_from_level(o.sensor_height).inverse()});
  }
  const double sweeps = std::max<long>(1, odo->sweeps);
  ctx.metric("stalks_per_sweep", static_cast<double>(odo->stalks) / sweeps);
  ctx.metric("stalks_matched_per_sweep", static_cast<double>(odo->matched) / sweeps);
  if (odo->labelled > 0) {
    ctx.metric("association_success",
               static_cast<double>(odo->correct) / static_cast<double>(odo->labelled));
  }
  if (odo->matchable > 0) {
    ctx.metric("association_recall",
               static_cast<double>(odo->correct) / static_cast<double>(odo->matchable));
  }
  ctx.metric("landmarks", static_cast<double>(map->landmarks.size()));
  ctx.metric("prior_sweeps", odo->prior_stretch.run_sweeps);
  ctx.metric("prior_stretches", odo->prior_stretch.run_stretches);
  if (const std::string open = open_stretch_summary(odo->prior_stretch); !open.empty()) {
    ctx.warn(open);
  }
  ctx.info(std::to_string(map->poses.size()) + " sweeps, " + std::to_string(map->landmarks.size()) +
           " map stalks, path " + std::to_string(t.path_length()) + " m");
  int confirmed = 0;
  for (const auto& l : map->landmarks) confirmed += l.hits >= o.min_hits;
  if (confirmed == 0) {
    ctx.warn("no map stalk was merged from min_hits (" + std::to_string(o.min_hits) +
             ") sweeps: the stalks of " + std::to_string(map->map_sweeps) + " of " +
             std::to_string(map->poses.size()) +
             " sweeps were merged (every map_every-th); the stalk map, stalk grid and plant map "
             "hold no stalk");
  }
  io.output("trajectory", std::move(t));
  io.output("map_cloud", map_cloud(*map, io.stamp()));
  io.output("stalk_map", landmark_samples(*map, o.min_hits, io.stamp()));
  io.output("stalk_grid", stalk_grid(*map, o.min_hits, o.grid_resolution, io.stamp()));
  io.output("plant_map", plant_map(*map, o.min_hits));
  return {};
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_maize_loam_pipeline() {
  PipelineBuilder<Config> b("maize_loam", "Maize-stalk semantic LOAM", param_table());
  b.description(
      "The maize paper's LiDAR odometry and mapping: piecewise ground filter, stalk "
      "seeds by DBSCAN, region growing and a RANSAC line per stalk, point-to-line "
      "odometry and mapping every 4 sweeps against a map of stalk lines.");
  b.input(InputSpec::stream("cloud", "PointCloud2")
              .describe("The LiDAR sweeps (x y z; agrisim's label and plant_id are used for "
                        "the Table 3 and 5 figures only)."));
  b.input(InputSpec::stream("odom", "Odometry")
              .may_be_absent()
              .describe("Wheel odometry: the motion prior (else constant velocity)."));
  b.step(StepDef::per_frame("ground", "Piecewise ground filter")
             .reads({"cloud", "odom"})
             .writes(
                 {"roi_cloud", "ground", "ground_cloud", "crop_cloud", "ground_counts", "wheel_at"})
             .keeps_state()
             .describe("ROI, range slices from the beam geometry, IQR gate, RANSAC plane per "
                       "slice, near-to-far validation (Sec. 2.3)."),
         run_ground, &Config::ground);
  b.step(StepDef::per_frame("stalks", "Stalk segmentation")
             .reads({"roi_cloud", "ground"})
             .writes({"seeds", "stalk_instances", "features"})
             .describe("Seed slice, DBSCAN, planting lines, region growing, RANSAC line per "
                       "stalk (Sec. 2.4, 2.5.1)."),
         run_stalks, &Config::stalks);
  b.step(StepDef::per_frame("odometry", "Stalk odometry")
             .reads({"features", "ground", "roi_cloud", "odom"})
             .writes({"odometry_state", "odometry_pose", "lines"})
             .keeps_state()
             .describe("Point-to-line voting and LM point-to-line least squares against the "
                       "previous sweep (Sec. 2.5.2, formula 7)."),
         run_odometry, &Config::odometry);
  b.step(StepDef::per_frame("mapping", "Stalk-line mapping")
             .reads({"features", "ground", "roi_cloud", "crop_cloud", "odometry_state"})
             .writes({"map_state", "pose"})
             .keeps_state()
             .describe("Every few sweeps: registration against the local stalk-line map "
                       "(Sec. 2.6)."),
         run_mapping, &Config::mapping);
  b.step(StepDef::batch("map", "Plant map")
             .reads({"map_state", "odometry_state"})
             .writes({"trajectory", "map_cloud", "stalk_map", "stalk_grid", "plant_map"})
             .describe("Trajectory, map cloud, stalk lines, stalk occupancy grid, plant map."),
         run_map, &Config::exports);
  b.exports({"trajectory", "map_cloud", "stalk_map", "stalk_grid", "plant_map"});
  return b.build();
}

}  // namespace agrimap::maize
