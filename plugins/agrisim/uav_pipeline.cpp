#include "uav_pipeline.h"

#include "recording.h"
#include "uav_output.h"

namespace agrisim {
namespace {

using agrimap::pipeline::ParamTable;

struct Config {
  std::string crop;
  double area_ha, row_length, row_spacing, plant_spacing, density, noise, missing_plants,
      grass_cover, overarching, pole_spacing, row_bend, row_bearing, easting, northing, elevation,
      raster_resolution;
  int epsg, seed;
};

std::shared_ptr<const ParamTable<Config>> table() {
  auto t = std::make_shared<ParamTable<Config>>();
  const auto spec = sim_param;
  t->add_enum(
      {"crop", "Crop", {}, {}, {}, {}, "", "Mixed berries or apple trees.", {}, {"simulate"}},
      &Config::crop, "berry", {"berry", "apple"});
  t->add_double(spec("area_ha", "Area", 0.001, 10, "ha", "Area of the rows (1.6 ha berry field)."),
                &Config::area_ha, 0.25);
  t->add_double(spec("row_length", "Row length", 5, 500, "m", "Along the rows."),
                &Config::row_length, 50.0);
  t->add_double(spec("row_spacing", "Row spacing", 0, 10, "m", "0: 2.0 m berry, 4.5 m apple."),
                &Config::row_spacing, 0.0);
  t->add_double(spec("plant_spacing", "Plant spacing", 0, 5, "m", "0: 0.6 m berry, 1.0 m apple."),
                &Config::plant_spacing, 0.0);
  t->add_double(spec("density", "Point density", 10, 5000, "1/m2",
                     "Points per square metre (703 berry field, 1618 apple orchard)."),
                &Config::density, 700.0);
  t->add_double(spec("noise", "Noise", 0, 0.5, "m", "Std of the reconstruction error per axis."),
                &Config::noise, 0.02);
  t->add_double(spec("missing_plants", "Missing plants", 0, 0.9, "", "Share of empty slots."),
                &Config::missing_plants, 0.08);
  t->add_double(spec("grass_cover", "Grass cover", 0, 3, "", "Grass tufts per lane area."),
                &Config::grass_cover, 0.5);
  t->add_double(spec("overarching", "Overarching branches", 0, 1, "",
                     "Share of plants with a branch reaching into the lane."),
                &Config::overarching, 0.15);
  t->add_double(spec("pole_spacing", "Pole spacing", 1, 50, "m", "Trellis poles along a row."),
                &Config::pole_spacing, 6.0);
  t->add_double(spec("row_bend", "Row bend", 0, 5, "m", "Sideways bend of the rows."),
                &Config::row_bend, 0.3);
  t->add_double(spec("row_bearing", "Row bearing", -180, 180, "deg", "Clockwise from grid north."),
                &Config::row_bearing, 10.0);
  t->add_double(spec("easting", "Easting", -1e7, 1e7, "m", "Field corner in the CRS."),
                &Config::easting, 361400.0);
  t->add_double(spec("northing", "Northing", -1e7, 1e7, "m", "Field corner in the CRS."),
                &Config::northing, 5815300.0);
  t->add_double(spec("elevation", "Elevation", -500, 9000, "m", "Ground height at the corner."),
                &Config::elevation, 38.0);
  t->add_int(spec("epsg", "EPSG code", 1024, 32767, "", "Projected CRS (25833: UTM 33N)."),
             &Config::epsg, 25833);
  t->add_double(spec("raster_resolution", "Raster cell", 0.02, 2, "m", "Label raster cell size."),
                &Config::raster_resolution, 0.1);
  t->add_int(spec("seed", "Seed", 0, 2147483647, "", "Same seed, same bytes."), &Config::seed, 1);
  return t;
}

std::string simulate(const Config& c, agrimap::pipeline::StepIO& io,
                     agrimap::pipeline::Context& ctx) {
  UavConfig u;
  u.crop = c.crop;
  u.area_ha = c.area_ha;
  u.row_length = c.row_length;
  u.row_spacing = c.row_spacing;
  u.plant_spacing = c.plant_spacing;
  u.density = c.density;
  u.noise = c.noise;
  u.missing_plants = c.missing_plants;
  u.grass_cover = c.grass_cover;
  u.overarching = c.overarching;
  u.pole_spacing = c.pole_spacing;
  u.row_bend = c.row_bend;
  u.row_bearing = c.row_bearing;
  u.easting = c.easting;
  u.northing = c.northing;
  u.elevation = c.elevation;
  u.epsg = c.epsg;
  u.raster_resolution = c.raster_resolution;
  u.seed = static_cast<std::uint64_t>(c.seed);
  auto scene = simulate_uav(u, ctx);
  if (!scene.ok()) return scene.error();
  ctx.info("simulated " + std::to_string(scene->cloud.frame.cloud->size()) + " points over " +
           std::to_string(scene->surveyed_area) + " m2, " + std::to_string(scene->rows) +
           " rows, " + std::to_string(scene->poles.size()) + " poles");
  io.output("survey", make_uav_exportable(std::move(*scene)));
  return {};
}

}  // namespace

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_uav_pipeline() {
  agrimap::pipeline::PipelineBuilder<Config> b("agrisim_uav", "Simulated UAV orchard survey",
                                               table());
  b.description(
      "The UAV lane-mapping paper's berry field or apple orchard as a photogrammetry-like "
      "coloured cloud (LAS 1.4 in a projected CRS) with missing plants, grass, overarching "
      "branches and trellis poles, plus its references: pole positions, a label raster and "
      "the centre lanes.");
  b.exports({"survey"});
  b.step({"simulate", "Simulate", 1, agrimap::pipeline::StepKind::kBatch, {}, {"survey"}},
         simulate);
  return b.build();
}

}  // namespace agrisim
