// The steps of uav_lanes; each reads only its stage's options.
#include "uav_lanes.h"

#include "io/geo/geojson.h"
#include "lane_graph_builder.h"

namespace agrimap::uav {

using pipeline::Context;
using pipeline::StepDef;
using pipeline::StepIO;

namespace {

std::string frame_of(const std::optional<GeoReference>& geo) {
  return geo && geo->epsg > 0 ? "EPSG:" + std::to_string(geo->epsg) : "map";
}

Status run_ground(const GroundOptions& o, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  if (!in.georef.georeferenced()) {
    ctx.warn("the cloud has no CRS: working in its local frame; exports say \"no CRS\"");
  }
  auto r = filter_ground(in, o, ctx);
  if (!r.ok()) return Error{r.error()};
  ctx.metric("ground_points", static_cast<double>(r->ground));
  ctx.metric("points_dropped", static_cast<double>(r->dropped));
  ctx.metric("iterations", r->iterations);
  ctx.metric("tiles", r->tiles);
  ctx.info(std::to_string(r->ground) + " of " + std::to_string(in.cloud->size()) +
           " points are ground; " + std::to_string(r->dropped) + " more than " +
           std::to_string(o.max_height) + " m above the cloth dropped; cloth settled after " +
           std::to_string(r->iterations) + " iterations");
  io.output("cloth", std::move(r->cloth));
  io.output("ground_cloud", std::move(r->cloud));
  return {};
}

Status run_grid(const GridOptions& o, StepIO& io, Context& ctx) {
  const auto& cloud = io.require<PointCloudFrame>("ground_cloud");
  auto grid = build_grid_map(cloud, io.require<csf::Cloth>("cloth"), o);
  if (!grid.ok()) return Error{grid.error()};
  grid->frame_id = frame_of(grid->geo);
  ctx.metric("cells", static_cast<double>(grid->data.size()));
  io.output("grid_map", std::move(*grid));
  return {};
}

Status run_structure(const StructureOptions& o, StepIO& io, Context& ctx) {
  auto s = compute_structure(io.require<OccupancyGrid>("grid_map"), o);
  if (!s.ok()) return Error{s.error()};
  ctx.metric("rows", static_cast<double>(s->rows.size()));
  ctx.metric("direction_deg", s->direction * 180.0 / 3.14159265358979323846);
  ctx.metric("kernels", s->kernels);
  ctx.info(std::to_string(s->rows.size()) + " rows at " +
           std::to_string(s->direction * 180.0 / 3.14159265358979323846) + " deg from +x, " +
           std::to_string(s->kernels) + " kernels, Otsu level " + std::to_string(s->otsu_level));
  OccupancyGrid map = std::move(s->map);
  s->map = {};
  io.output("structure_map", std::move(map));
  io.output("structure", std::move(*s));
  return {};
}

Status run_topology(const TopologyOptions& o, StepIO& io, Context& ctx) {
  const auto& map = io.require<OccupancyGrid>("structure_map");
  auto t = compute_topology(map, o);
  if (!t.ok()) return Error{t.error()};
  if (boost::num_edges(t->graph) == 0) {
    return Error{"topology: no lane is left after pruning (no structure to route along)"};
  }
  ctx.metric("nodes", static_cast<double>(boost::num_vertices(t->graph)));
  ctx.metric("edges", static_cast<double>(boost::num_edges(t->graph)));
  ctx.metric("pruned_ends", static_cast<double>(t->pruned_ends));
  ctx.metric("pruned_narrow", static_cast<double>(t->pruned_narrow));
  auto graph = to_lane_graph(t->graph, map.frame_id);
  if (!graph.ok()) return Error{"topology: " + graph.error()};
  io.output("lane_graph", std::move(*graph));
  io.output("topology", std::move(*t));
  return {};
}

Status run_lanes(const LaneOptions& o, StepIO& io, Context& ctx) {
  const auto& topo = io.require<TopologyResult>("topology");
  const auto& s = io.require<StructureResult>("structure");
  const auto& map = io.require<OccupancyGrid>("structure_map");
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ends;
  if (o.start_goal_file.empty()) {
    ends = row_end_pairs(s);
  } else {
    auto pts = io::read_geojson_features(o.start_goal_file);
    if (!pts.ok()) return Error{pts.error()};
    std::vector<Eigen::Vector2d> p;
    for (const auto& f : *pts) {
      if (f.geometry_type == "Point") p.push_back(f.parts.front().front());
    }
    if (p.size() < 2 || p.size() % 2) {
      return Error{o.start_goal_file + ": needs pairs of Point features (start, goal)"};
    }
    for (std::size_t i = 0; i + 1 < p.size(); i += 2) ends.emplace_back(p[i], p[i + 1]);
  }
  if (ends.empty()) return Error{"no rows found: fewer than two rows, so no lane between rows"};
  std::vector<Polyline> lanes;
  LaneGraphBuilder out;
  for (const auto& [a, b] : ends) {
    auto path = shortest_lane(topo.graph, a, b);
    if (!path.ok()) {
      ctx.warn(path.error());
      continue;
    }
    Polyline lane = o.start_goal_file.empty() ? clip_to_row_ends(*path, s, a, b) : *path;
    if (lane.size() < 2) continue;
    // The graph product keeps a vertex every 0.5 m (the files keep every 0.1 m cell of the
    // path).
    std::uint64_t prev = out.node(lane.front());
    Eigen::Vector2d last = lane.front();
    for (std::size_t i = 1; i < lane.size(); ++i) {
      if (i + 1 < lane.size() && (lane[i] - last).norm() < 0.5) continue;
      last = lane[i];
      const std::uint64_t id = out.node(lane[i]);
      out.edge(prev, id, 0.0);
      prev = id;
    }
    lanes.push_back(std::move(lane));
  }
  if (lanes.empty()) return Error{"lanes: no lane could be planned"};
  ctx.metric("lanes", static_cast<double>(lanes.size()));
  io.output("lane_files", make_lane_files(io.require<LaneGraph>("lane_graph"), lanes, map.geo));
  auto graph = out.build(map.frame_id);
  if (!graph.ok()) return Error{"lanes: " + graph.error()};
  io.output("lanes", std::move(*graph));
  return {};
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_pipeline() {
  pipeline::PipelineBuilder<Config> b("uav_lanes", "UAV lane mapping", param_table());
  b.description(
      "Lanes for a ground robot from a UAV photogrammetry cloud of an orchard: CSF ground, "
      "grid map, structure map, Voronoi lane graph, Dijkstra lanes (uav-orchard-lane-mapping).");
  b.input(pipeline::InputSpec::stream("cloud", "PointCloud2").describe("The orchard's cloud."));
  b.exports({"ground_cloud", "grid_map", "structure_map", "lane_files"});
  b.step(StepDef::per_frame("ground", "Ground (CSF)")
             .reads({"cloud"})
             .writes({"ground_cloud", "cloth"}),
         run_ground, &Config::ground);
  b.step(
      StepDef::per_frame("grid", "Grid map").reads({"ground_cloud", "cloth"}).writes({"grid_map"}),
      run_grid, &Config::grid);
  b.step(StepDef::per_frame("structure", "Structure map")
             .reads({"grid_map"})
             .writes({"structure_map", "structure"}),
         run_structure, &Config::structure);
  b.step(StepDef::per_frame("topology", "Lane graph")
             .reads({"structure_map"})
             .writes({"lane_graph", "topology"}),
         run_topology, &Config::topology);
  b.step(StepDef::per_frame("lanes", "Lanes")
             .reads({"topology", "structure", "structure_map", "lane_graph"})
             .writes({"lanes", "lane_files"}),
         run_lanes, &Config::lanes);
  return b.build();
}

}  // namespace agrimap::uav
