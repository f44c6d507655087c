#include "greenhouse_pipeline.h"

#include <algorithm>

#include "greenhouse_sim.h"
#include "sim_pipeline.h"

namespace agrimap::agrisim {
namespace {

using pipeline::ParamTable;
using Run = GreenhouseRunConfig;

void declare(ParamTable<Run>& t) {
  t.param("rows", "Crop rows")
      .range(1, 20)
      .help("Number of suspended-crop rows.")
      .bind(&Run::scene, &GreenhouseConfig::rows);
  t.param("row_length", "Row length")
      .range(0.5, 100)
      .unit("m")
      .help("First to last leaf of a row.")
      .bind(&Run::scene, &GreenhouseConfig::row_length);
  t.param("row_height", "Row height")
      .range(0.5, 4)
      .unit("m")
      .help("Top of the canopy.")
      .bind(&Run::scene, &GreenhouseConfig::row_height);
  t.param("row_spacing", "Row spacing")
      .range(0.6, 5)
      .unit("m")
      .help("Row centre to row centre.")
      .bind(&Run::scene, &GreenhouseConfig::row_spacing);
  t.param("plant_pitch", "Plant pitch")
      .range(0.05, 2)
      .unit("m")
      .help("Nominal plant-set spacing.")
      .bind(&Run::scene, &GreenhouseConfig::plant_pitch);
  t.param("row_gap", "Row gap")
      .range(0, 1)
      .unit("m")
      .help("Empty gap between plant sets.")
      .bind(&Run::scene, &GreenhouseConfig::row_gap);
  t.param("canopy_width", "Canopy width")
      .range(0.1, 1.5)
      .unit("m")
      .help("Canopy across the row.")
      .bind(&Run::scene, &GreenhouseConfig::canopy_width);
  t.param("lad", "Leaf area density")
      .range(0, 20)
      .unit("m2/m3")
      .help("Leaf area per canopy volume; the afpcp paper uses 2.945 to 5.301.")
      .bind(&Run::scene, &GreenhouseConfig::lad);
  t.param("leaf_area_cm2", "Leaf area")
      .range(1, 500)
      .stored_as("cm2", 1e-4)  // the member is in m^2
      .help("Mean area of one leaf.")
      .bind(&Run::scene, &GreenhouseConfig::leaf_area);
  t.param("lidar_rings", "LiDAR rings")
      .range(1, 128)
      .help("Rings over -15..+15 deg.")
      .bind(&Run::lidar, &LidarConfig::rings);
  t.param("azimuth_steps", "Azimuth steps")
      .range(90, 7200)
      .help("Firings per turn.")
      .bind(&Run::lidar, &LidarConfig::azimuth_steps);
  t.param("lidar_rate", "LiDAR rate")
      .range(1, 40)
      .unit("Hz")
      .help("Turns per second.")
      .bind(&Run::lidar, &LidarConfig::rate);
  t.param("range_noise", "Range noise")
      .range(0, 0.5)
      .unit("m")
      .help("Std of the range error.")
      .bind(&Run::lidar, &LidarConfig::range_noise);
  t.param("sensor_height", "Sensor height")
      .range(0.1, 3)
      .unit("m")
      .help("LiDAR above the floor.")
      .bind(&Run::sensor_height);
  t.param("speed", "Speed")
      .range(0.05, 3)
      .unit("m/s")
      .help("Constant driving speed.")
      .bind(&Run::speed);
  t.param("duration", "Duration")
      .range(0, 3600)
      .unit("s")
      .help("Driving time; 0 drives every aisle.")
      .bind(&Run::duration);
  declare_robot_params(t, &Run::scene, &GreenhouseConfig::seed);
}

Expected<GreenhouseRun> simulate(const Run& config, pipeline::Context& ctx) {
  Run c = config;
  // Lower densities prune the full-density leaves; a denser run is its own full density.
  c.scene.lad_full = std::max(c.scene.lad, c.scene.lad_full);
  return simulate_greenhouse(c, ctx);
}

pipeline::ExportablePtr publish(GreenhouseRun run, const Run& c, pipeline::Context& ctx) {
  ctx.info("simulated " + std::to_string(run.stats.rays) + " rays, " +
           std::to_string(run.stats.returns) + " returns");
  return make_exportable(std::move(run.recording), bag_compression(c.compression));
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_greenhouse_pipeline() {
  return make_sim_pipeline(
      {"agrisim_greenhouse", "Simulated greenhouse",
       "The afpcp paper's greenhouse: three suspended-crop rows, a 16-ring LiDAR on a "
       "differential-drive robot driving every aisle; writes a ROS 1 bag, the true "
       "trajectory and the scene.",
       "recording"},
      declare, simulate, publish);
}

}  // namespace agrimap::agrisim
