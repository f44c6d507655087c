#include "orchard_pipeline.h"

#include "orchard_sim.h"
#include "sim_pipeline.h"

namespace agrimap::agrisim {
namespace {

using pipeline::ParamTable;
using Run = OrchardRunConfig;

void declare_scene(ParamTable<Run>& t) {
  t.param("variant", "Crop")
      .choices({"apple", "vineyard"})
      .help("Apple orchard or vineyard.")
      .bind(&Run::scene, &OrchardConfig::variant);
  t.param("row_length", "Row length")
      .range(2, 200)
      .unit("m")
      .help("The paper drives 16 or 32 m.")
      .bind(&Run::scene, &OrchardConfig::row_length);
  t.param("lane_width", "Lane width")
      .range(1, 8)
      .unit("m")
      .help("Row centre to row centre.")
      .bind(&Run::scene, &OrchardConfig::lane_width);
  t.param("plant_spacing", "Plant spacing")
      .range(0.3, 5)
      .unit("m")
      .help("Along the row.")
      .bind(&Run::scene, &OrchardConfig::plant_spacing);
  t.param("missing_plants", "Missing plants")
      .range(0, 0.9)
      .help("Share of gaps.")
      .bind(&Run::scene, &OrchardConfig::missing_plants);
}

void declare_laser(ParamTable<Run>& t) {
  t.param("mount_height", "Laser height")
      .range(0.1, 2.5)
      .unit("m")
      .help("0.4 m sees trunks, 1.2 m the canopy (the paper's two mountings).")
      .bind(&Run::mount_height);
  t.param("speed", "Speed")
      .range(0.05, 3)
      .unit("m/s")
      .help("Constant driving speed.")
      .bind(&Run::speed);
  t.param("fov", "Field of view")
      .range(10, 360)
      .unit("deg")  // Laser2dConfig::fov is in degrees
      .help("SICK TiM310: 270 deg.")
      .bind(&Run::laser, &Laser2dConfig::fov);
  t.param("resolution", "Angular step")
      .range(0.1, 5)
      .unit("deg")
      .help("Between beams.")
      .bind(&Run::laser, &Laser2dConfig::resolution);
  t.param("laser_rate", "Scan rate")
      .range(1, 100)
      .unit("Hz")
      .help("Scans per second.")
      .bind(&Run::laser, &Laser2dConfig::rate);
  t.param("range_max", "Maximum range")
      .range(0.5, 100)
      .unit("m")
      .help("TiM310: 4 m.")
      .bind(&Run::laser, &Laser2dConfig::range_max);
  t.param("range_noise", "Range noise")
      .range(0, 0.5)
      .unit("m")
      .help("Std of the range error.")
      .bind(&Run::laser, &Laser2dConfig::range_noise);
  t.param("odometry", "Record odometry")
      .help("Also record noisy wheel odometry on /odom.")
      .bind(&Run::record_odometry);
}

void declare(ParamTable<Run>& t) {
  declare_scene(t);
  declare_laser(t);
  declare_robot_params(t, &Run::scene, &OrchardConfig::seed);
}

pipeline::ExportablePtr publish(OrchardRun run, const Run& c, pipeline::Context& ctx) {
  ctx.info("simulated " + std::to_string(run.scans) + " scans past " + std::to_string(run.plants) +
           " plants");
  return make_exportable(std::move(run.recording), bag_compression(c.compression));
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_orchard_pipeline() {
  return make_sim_pipeline(
      {"agrisim_orchard", "Simulated orchard row",
       "Apple or vineyard rows either side of a lane, a planar laser at 0.4 or 1.2 m, "
       "optional noisy odometry; writes a ROS 1 bag and the true trajectory.",
       "recording"},
      declare, simulate_orchard, publish);
}

}  // namespace agrimap::agrisim
