// End to end on agrisim's berry scene (0.1 ha of rows): the grid and structure maps against
// the scene's label raster, the lanes against its reference centre lanes.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval/grid_labels.h"
#include "eval/path_metrics.h"
#include "io/las/las_reader.h"
#include "pipeline/preset.h"
#include "pipeline/session.h"
#include "uav.h"
#include "uav_lanes.h"
#include "uav_output.h"

namespace agrimap::uav {
namespace {

using pipeline::Product;
using pipeline::RunState;

eval::LabelRaster raster_of(const OccupancyGrid& labels) {
  eval::LabelRaster r{labels.geometry, {}};
  for (std::int8_t v : labels.data) r.codes.push_back(static_cast<std::uint8_t>(v));
  return r;
}

// The value of `e`, or a failure and T{} (no crash on an error).
template <class T>
T value_or_fail(Expected<T> e) {
  EXPECT_TRUE(e.ok()) << e.error();
  return e.ok() ? std::move(*e) : T{};
}

// What one run on a simulated scene measured.
struct SceneRun {
  eval::GridLabelMetrics grid, structure;
  std::size_t rows_found = 0, rows = 0;
  eval::LaneDeviationResult all, inside;  // inside: samples within 1 m of a reference lane
};

// Simulates `cfg`, writes and reads back its uav.las, runs uav_lanes with the shipped preset
// `preset` (plugins/uav_lanes/presets), as `agrimap-cli run --preset` does.
SceneRun run_scene(const agrisim::UavConfig& cfg, const std::string& preset) {
  SceneRun r;
  pipeline::Context sim_ctx;
  auto scene = agrisim::simulate_uav(cfg, sim_ctx);
  EXPECT_TRUE(scene.ok()) << scene.error();
  if (!scene.ok()) return r;
  // Through the files a user has: uav.las read back as agrimap reads it (CRS, origin).
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("uav_lanes_e2e_" + cfg.crop)).string();
  std::filesystem::create_directories(dir);
  auto files = agrisim::make_uav_exportable(*scene)->write(dir, sim_ctx);
  EXPECT_TRUE(files.ok()) << files.error();
  auto las = io::read_las(dir + "/uav.las");
  EXPECT_TRUE(las.ok()) << las.error();
  if (!las.ok()) return r;
  const auto def = make_pipeline();
  auto p = pipeline::load_preset(
      std::string(AGRIMAP_SOURCE_DIR) + "/plugins/uav_lanes/presets/" + preset + ".json",
      [&](const std::string& id) { return id == def->id ? def : nullptr; });
  EXPECT_TRUE(p.ok()) << p.error();
  if (!p.ok()) return r;
  auto source =
      std::make_shared<pipeline::MemoryFrameSource>(std::vector<pipeline::MemoryFrameSource::Frame>{
          {0.0, {{"cloud", Product::make(las->frame, 0)}}}});
  pipeline::Session s(def, source);
  EXPECT_TRUE(s.set_params(p->values).empty());
  const auto out = s.run();
  EXPECT_EQ(out.state, RunState::kDone) << out.error;
  if (out.state != RunState::kDone) return r;
  const auto& products = s.products();
  const auto labels = raster_of(scene->labels);
  r.grid = value_or_fail(
      eval::compute_grid_label_metrics(*products.at("grid_map").get<OccupancyGrid>(), labels));
  // The structure map's reference is the crop row area (paper Sec. 2.6): crop row = positive.
  eval::GridLabelOptions rows;
  rows.codes.classes[2] = eval::LabelClass::kCrops;
  r.structure = value_or_fail(eval::compute_grid_label_metrics(
      *products.at("structure_map").get<OccupancyGrid>(), labels, rows));
  r.rows_found = products.at("structure").get<StructureResult>()->rows.size();
  r.rows = scene->rows;
  std::vector<eval::Polyline> lanes;
  const auto* lane_graph = products.at("lanes").get<LaneGraph>();
  for (const auto& e : lane_graph->edges()) {
    lanes.push_back({lane_graph->node(e.start_id)->position, lane_graph->node(e.end_id)->position});
  }
  std::vector<eval::Polyline> reference(scene->lanes.begin(), scene->lanes.end());
  r.all = value_or_fail(eval::compute_lane_deviation(lanes, reference));
  eval::LaneDeviationOptions near;
  near.max_distance = 1.0;
  r.inside = value_or_fail(eval::compute_lane_deviation(lanes, reference, near));
  std::printf(
      "%s: grid mIoU %.3f F1 %.3f | structure mIoU %.3f F1 %.3f | rows %zu of %zu | MAE %.3f m "
      "RMSE %.3f m; within 1 m MAE %.3f RMSE %.3f, %zu of %zu samples left out\n",
      cfg.crop.c_str(), r.grid.miou, r.grid.f1, r.structure.miou, r.structure.f1, r.rows_found,
      r.rows, r.all.mae, r.all.rmse, r.inside.mae, r.inside.rmse, r.inside.beyond_max,
      r.all.distances.count);
  return r;
}

TEST(UavE2e, BerrySceneGridStructureAndLanes) {
  agrisim::UavConfig cfg;
  cfg.area_ha = 0.1;
  const SceneRun r = run_scene(cfg, "berry");
  // Measured (docs/benchmarks/uav.md): grid mIoU 0.86, structure 0.76, MAE 0.035 m within 1 m;
  // the paper has 0.87 / 0.87 / 0.09-0.12 m. The bounds hold today's numbers with a margin.
  EXPECT_GT(r.grid.miou, 0.80);
  EXPECT_GT(r.structure.miou, 0.70);
  // Every row is found; the hedge along the west edge is one more band.
  EXPECT_GE(r.rows_found, r.rows);
  EXPECT_LE(r.rows_found, r.rows + 1);
  EXPECT_LT(r.all.mae, 1.0);
  // Along the lanes that have a reference (samples within 1 m of one): the paper's accuracy.
  EXPECT_LT(r.inside.mae, 0.10);
  EXPECT_LT(r.inside.rmse, 0.12);
  // The hedge's lane (no reference) and the lane ends past the last poles.
  EXPECT_LT(r.inside.beyond_max, r.inside.distances.count / 2);
}

// The apple preset on a scene it was not chosen on (chosen on seed 2, 0.4 ha): trees taller
// than the paper's 2 m cut and wider than its 0.7 m crop width.
TEST(UavE2e, AppleSceneWithTheApplePreset) {
  agrisim::UavConfig cfg;
  cfg.crop = "apple";
  cfg.area_ha = 0.25;
  cfg.seed = 3;
  const SceneRun r = run_scene(cfg, "apple");
  EXPECT_GT(r.grid.miou, 0.80);
  EXPECT_GT(r.structure.miou, 0.80);
  EXPECT_GE(r.rows_found, r.rows);
  EXPECT_LE(r.rows_found, r.rows + 1);
  // Measured: grid 0.87, structure 0.85, MAE 0.088 m within 1 m (paper 0.09 m).
  EXPECT_LT(r.inside.mae, 0.11);
  EXPECT_LT(r.inside.beyond_max, r.inside.distances.count / 2);
}

}  // namespace
}  // namespace agrimap::uav
