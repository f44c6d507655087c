#include "maize_pipeline.h"

#include "maize_sim.h"
#include "sim_pipeline.h"

namespace agrimap::agrisim {
namespace {

using pipeline::ParamTable;
using Run = MaizeRunConfig;

void declare_field(ParamTable<Run>& t) {
  t.param("growth_days", "Growth stage")
      .choices({"20", "48", "60", "95"})  // GrowthStage's order
      .unit("days")
      .help("Days after sowing: mean plant height 0.40 / 0.73 / 0.82 / 2.12 m.")
      .bind(&Run::field, &MaizeConfig::stage);
  t.param("rows", "Maize rows")
      .range(2, 60)
      .help("Number of rows.")
      .bind(&Run::field, &MaizeConfig::rows);
  t.param("row_length", "Row length")
      .range(1, 500)
      .unit("m")
      .help("Along the rows.")
      .bind(&Run::field, &MaizeConfig::row_length);
  t.param("headland", "Headland")
      .range(0.5, 100)
      .unit("m")
      .help("Bare ground beyond the row ends and the outer rows.")
      .bind(&Run::field, &MaizeConfig::headland);
  t.param("row_spacing", "Row spacing")
      .range(0.3, 2)
      .unit("m")
      .help("Row centre to row centre.")
      .bind(&Run::field, &MaizeConfig::row_spacing);
  t.param("plant_spacing", "Plant spacing")
      .range(0.05, 2)
      .unit("m")
      .help("Along the row.")
      .bind(&Run::field, &MaizeConfig::plant_spacing);
  t.param("slope_along", "Slope along rows")
      .range(-0.3, 0.3)
      .help("dz/dx of the ground.")
      .bind(&Run::field, &MaizeConfig::slope_along);
  t.param("slope_across", "Slope across rows")
      .range(-0.3, 0.3)
      .help("dz/dy of the ground.")
      .bind(&Run::field, &MaizeConfig::slope_across);
  t.param("bumps", "Bumps")
      .range(0, 100)
      .unit("1/100 m2")
      .help("Bumps and hollows per 100 m2.")
      .bind(&Run::field, &MaizeConfig::bumps_per_100m2);
  t.param("bump_height", "Bump height")
      .range(0, 1)
      .unit("m")
      .help("Mean bump amplitude.")
      .bind(&Run::field, &MaizeConfig::bump_height);
  t.param("wind", "Wind sway")
      .range(0, 0.5)
      .unit("m")
      .help("Leaf-tip sway amplitude.")
      .bind(&Run::field, &MaizeConfig::wind);
}

void declare_run(ParamTable<Run>& t) {
  t.param("tilt", "LiDAR tilt")
      .range(-15, 0)
      .unit("deg")  // LidarConfig::tilt is in degrees
      .help("Mounting pitch; down is negative.")
      .bind(&Run::lidar, &LidarConfig::tilt);
  t.param("sensor_height", "Sensor height")
      .range(0.3, 3)
      .unit("m")
      .help("LiDAR above the ground.")
      .bind(&Run::sensor_height);
  t.param("azimuth_steps", "Azimuth steps")
      .range(90, 7200)
      .help("Firings per turn (RS-LiDAR-32: 1800 at 10 Hz).")
      .bind(&Run::lidar, &LidarConfig::azimuth_steps);
  t.param("range_noise", "Range noise")
      .range(0, 0.5)
      .unit("m")
      .help("Std of the range error.")
      .bind(&Run::lidar, &LidarConfig::range_noise);
  t.param("speed", "Speed")
      .range(0.05, 3)
      .unit("m/s")
      .help("Constant driving speed.")
      .bind(&Run::speed);
  t.param("passes", "Passes")
      .range(1, 59)
      .help("Lanes driven (the middle ones).")
      .bind(&Run::passes);
  t.param("duration", "Duration")
      .range(0, 3600)
      .unit("s")
      .help("Driving time; 0 drives every pass.")
      .bind(&Run::duration);
  t.param("gnss_rate", "GNSS rate")
      .range(1, 100)
      .unit("Hz")
      .help("Ground-truth pose rate.")
      .bind(&Run::gnss_rate);
  t.param("gnss_noise", "GNSS noise")
      .range(0, 1)
      .unit("m")
      .help("Std of the ground-truth position.")
      .bind(&Run::gnss_noise);
}

void declare(ParamTable<Run>& t) {
  declare_field(t);
  declare_run(t);
  declare_robot_params(t, &Run::field, &MaizeConfig::seed);
}

pipeline::ExportablePtr publish(MaizeRun run, const Run& c, pipeline::Context& ctx) {
  ctx.info("simulated " + std::to_string(run.stats.rays) + " rays, " +
           std::to_string(run.stats.returns) + " returns, " +
           std::to_string(run.field->plants.size()) + " plants");
  return make_exportable(std::move(run.recording), bag_compression(c.compression));
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_maize_pipeline() {
  return make_sim_pipeline(
      {"agrisim_maize", "Simulated maize field",
       "The semantic-LOAM paper's maize field: rows at 20-95 days of growth on uneven ground, "
       "a tilted 32-ring LiDAR at 1.2 m driving the lanes at 0.5 m/s, leaves swaying in the "
       "wind; writes a ROS 1 bag whose points carry their true class and plant id, the "
       "GNSS-like true trajectory and the scene.",
       "recording"},
      declare, simulate_maize, publish);
}

}  // namespace agrimap::agrisim
