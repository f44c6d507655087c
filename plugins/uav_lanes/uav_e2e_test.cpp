// End to end on agrisim's berry scene (0.1 ha of rows): the grid and structure maps against
// the scene's label raster, the lanes against its reference centre lanes.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval/grid_labels.h"
#include "eval/path_metrics.h"
#include "io/las/las_reader.h"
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

TEST(UavE2e, BerrySceneGridStructureAndLanes) {
  agrisim::UavConfig cfg;
  cfg.area_ha = 0.1;
  pipeline::Context sim_ctx;
  auto scene = agrisim::simulate_uav(cfg, sim_ctx);
  ASSERT_TRUE(scene.ok()) << scene.error();
  // Through the files a user has: uav.las read back as agrimap reads it (CRS, origin).
  const std::string dir = (std::filesystem::temp_directory_path() / "uav_lanes_e2e").string();
  std::filesystem::create_directories(dir);
  auto files = agrisim::make_uav_exportable(*scene)->write(dir, sim_ctx);
  ASSERT_TRUE(files.ok()) << files.error();
  auto las = io::read_las(dir + "/uav.las");
  ASSERT_TRUE(las.ok()) << las.error();
  auto source =
      std::make_shared<pipeline::MemoryFrameSource>(std::vector<pipeline::MemoryFrameSource::Frame>{
          {0.0, {{"cloud", Product::make(las->frame, 0)}}}});
  pipeline::Session s(make_pipeline(), source);
  const auto out = s.run();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  const auto& p = s.products();
  const auto labels = raster_of(scene->labels);
  auto grid = eval::compute_grid_label_metrics(*p.at("grid_map").get<OccupancyGrid>(), labels);
  ASSERT_TRUE(grid.ok()) << grid.error();
  // The structure map's reference is the crop row area (paper Sec. 2.6): crop row = positive.
  eval::GridLabelOptions rows;
  rows.codes.classes[2] = eval::LabelClass::kCrops;
  auto structure =
      eval::compute_grid_label_metrics(*p.at("structure_map").get<OccupancyGrid>(), labels, rows);
  ASSERT_TRUE(structure.ok()) << structure.error();
  const auto* st = p.at("structure").get<StructureResult>();
  std::vector<eval::Polyline> lanes;
  const auto* lane_graph = p.at("lanes").get<LaneGraph>();
  for (const auto& e : lane_graph->edges()) {
    lanes.push_back({lane_graph->node(e.start_id)->position, lane_graph->node(e.end_id)->position});
  }
  std::vector<eval::Polyline> reference(scene->lanes.begin(), scene->lanes.end());
  auto mae = eval::compute_lane_deviation(lanes, reference);
  ASSERT_TRUE(mae.ok()) << mae.error();
  std::printf(
      "grid: mIoU %.3f acc %.3f F1 %.3f F2 %.3f | structure: mIoU %.3f acc %.3f F1 %.3f "
      "F2 %.3f | rows %zu of %zu | lanes %zu, MAE %.3f m RMSE %.3f m\n",
      grid->miou, grid->accuracy, grid->f1, grid->f2, structure->miou, structure->accuracy,
      structure->f1, structure->f2, st->rows.size(), scene->rows, lanes.size(), mae->mae,
      mae->rmse);
  // Measured (see docs/benchmarks/uav.md): grid mIoU 0.56, structure 0.73, MAE 0.77 m; the
  // paper has 0.87 / 0.87 / 0.09-0.12 m. The bounds hold today's numbers with a margin.
  EXPECT_GT(grid->miou, 0.50);
  EXPECT_GT(structure->miou, 0.65);
  // Every row is found; the hedge along the west edge is one more band.
  EXPECT_GE(st->rows.size(), scene->rows);
  EXPECT_LE(st->rows.size(), scene->rows + 1);
  EXPECT_LT(mae->mae, 1.0);
  // Along the lanes that have a reference (samples within 1 m of one): the paper's accuracy.
  eval::LaneDeviationOptions near;
  near.max_distance = 1.0;
  auto inside = eval::compute_lane_deviation(lanes, reference, near);
  ASSERT_TRUE(inside.ok()) << inside.error();
  std::printf("within 1 m: MAE %.3f m RMSE %.3f m, %zu of %zu samples left out\n", inside->mae,
              inside->rmse, inside->beyond_max, inside->beyond_max + inside->distances.count);
  EXPECT_LT(inside->mae, 0.10);
  EXPECT_LT(inside->rmse, 0.12);
  // The hedge's lane (no reference) and the lane ends past the last poles.
  EXPECT_LT(inside->beyond_max, inside->distances.count / 2);
}

}  // namespace
}  // namespace agrimap::uav
