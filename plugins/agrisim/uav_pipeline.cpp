#include "uav_pipeline.h"

#include "sim_pipeline.h"
#include "uav_output.h"

namespace agrimap::agrisim {
namespace {

using pipeline::ParamTable;

void declare_field(ParamTable<UavConfig>& t) {
  t.param("crop", "Crop")
      .choices({"berry", "apple"})
      .help("Mixed berries or apple trees.")
      .bind(&UavConfig::crop);
  t.param("area_ha", "Area")
      .range(0.001, 10)
      .unit("ha")
      .help("Area of the rows (1.6 ha berry field).")
      .bind(&UavConfig::area_ha);
  t.param("row_length", "Row length")
      .range(5, 500)
      .unit("m")
      .help("Along the rows.")
      .bind(&UavConfig::row_length);
  t.param("row_spacing", "Row spacing")
      .range(0, 10)
      .unit("m")
      .help("0: 2.0 m berry, 4.5 m apple.")
      .bind(&UavConfig::row_spacing);
  t.param("plant_spacing", "Plant spacing")
      .range(0, 5)
      .unit("m")
      .help("0: 0.6 m berry, 1.0 m apple.")
      .bind(&UavConfig::plant_spacing);
  t.param("density", "Point density")
      .range(10, 5000)
      .unit("1/m2")
      .help("Points per square metre (703 berry field, 1618 apple orchard).")
      .bind(&UavConfig::density);
  t.param("noise", "Noise")
      .range(0, 0.5)
      .unit("m")
      .help("Std of the reconstruction error per axis.")
      .bind(&UavConfig::noise);
  t.param("missing_plants", "Missing plants")
      .range(0, 0.9)
      .help("Share of empty slots.")
      .bind(&UavConfig::missing_plants);
  t.param("grass_cover", "Grass cover")
      .range(0, 3)
      .help("Grass tufts per lane area.")
      .bind(&UavConfig::grass_cover);
  t.param("overarching", "Overarching branches")
      .range(0, 1)
      .help("Share of plants with a branch reaching into the lane.")
      .bind(&UavConfig::overarching);
  t.param("pole_spacing", "Pole spacing")
      .range(1, 50)
      .unit("m")
      .help("Trellis poles along a row.")
      .bind(&UavConfig::pole_spacing);
  t.param("row_bend", "Row bend")
      .range(0, 5)
      .unit("m")
      .help("Sideways bend of the rows.")
      .bind(&UavConfig::row_bend);
  t.param("row_bearing", "Row bearing")
      .range(-180, 180)
      .unit("deg")  // UavConfig::row_bearing is in degrees
      .help("Clockwise from grid north.")
      .bind(&UavConfig::row_bearing);
}

void declare_georeference(ParamTable<UavConfig>& t) {
  t.param("easting", "Easting")
      .range(-1e7, 1e7)
      .unit("m")
      .help("Field corner in the CRS.")
      .bind(&UavConfig::easting);
  t.param("northing", "Northing")
      .range(-1e7, 1e7)
      .unit("m")
      .help("Field corner in the CRS.")
      .bind(&UavConfig::northing);
  t.param("elevation", "Elevation")
      .range(-500, 9000)
      .unit("m")
      .help("Ground height at the corner.")
      .bind(&UavConfig::elevation);
  t.param("epsg", "EPSG code")
      .range(1024, 32767)
      .help("Projected CRS (25833: UTM 33N).")
      .bind(&UavConfig::epsg);
  t.param("raster_resolution", "Raster cell")
      .range(0.02, 2)
      .unit("m")
      .help("Label raster cell size.")
      .bind(&UavConfig::raster_resolution);
}

void declare(ParamTable<UavConfig>& t) {
  declare_field(t);
  declare_georeference(t);
  declare_seed(t).bind(&UavConfig::seed);
}

pipeline::ExportablePtr publish(UavScene scene, const UavConfig&, pipeline::Context& ctx) {
  ctx.info("simulated " + std::to_string(scene.cloud.frame.cloud->size()) + " points over " +
           std::to_string(scene.surveyed_area) + " m2, " + std::to_string(scene.rows) + " rows, " +
           std::to_string(scene.poles.size()) + " poles");
  return make_uav_exportable(std::move(scene));
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_uav_pipeline() {
  return make_sim_pipeline(
      {"agrisim_uav", "Simulated UAV orchard survey",
       "The UAV lane-mapping paper's berry field or apple orchard as a photogrammetry-like "
       "coloured cloud (LAS 1.4 in a projected CRS) with missing plants, grass, overarching "
       "branches and trellis poles, plus its references: pole positions, a label raster and "
       "the centre lanes.",
       "survey"},
      declare, simulate_uav, publish);
}

}  // namespace agrimap::agrisim
