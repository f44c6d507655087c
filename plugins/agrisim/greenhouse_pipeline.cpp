#include "greenhouse_pipeline.h"

#include "greenhouse_sim.h"

namespace agrisim {
namespace {

using agrimap::pipeline::ParamTable;

// Flat, so that the table binds every figure directly.
struct Config : RobotSimParams {
  int rows;
  double row_length, row_height, row_spacing, plant_pitch, row_gap, canopy_width, lad,
      leaf_area_cm2;
  int lidar_rings, azimuth_steps;
  double lidar_rate, range_noise, sensor_height;
  double speed, duration;
};

std::shared_ptr<const ParamTable<Config>> table() {
  auto t = std::make_shared<ParamTable<Config>>();
  const auto spec = sim_param;
  t->add_int(spec("rows", "Crop rows", 1, 20, "", "Number of suspended-crop rows."), &Config::rows,
             3);
  t->add_double(spec("row_length", "Row length", 0.5, 100, "m", "First to last leaf of a row."),
                &Config::row_length, 3.985);
  t->add_double(spec("row_height", "Row height", 0.5, 4, "m", "Top of the canopy."),
                &Config::row_height, 1.3);
  t->add_double(spec("row_spacing", "Row spacing", 0.6, 5, "m", "Row centre to row centre."),
                &Config::row_spacing, 1.2);
  t->add_double(spec("plant_pitch", "Plant pitch", 0.05, 2, "m", "Nominal plant-set spacing."),
                &Config::plant_pitch, 0.2);
  t->add_double(spec("row_gap", "Row gap", 0, 1, "m", "Empty gap between plant sets."),
                &Config::row_gap, 0.08);
  t->add_double(spec("canopy_width", "Canopy width", 0.1, 1.5, "m", "Canopy across the row."),
                &Config::canopy_width, 0.4);
  t->add_double(spec("lad", "Leaf area density", 0, 20, "m2/m3",
                     "Leaf area per canopy volume; the afpcp paper uses 2.945 to 5.301."),
                &Config::lad, 5.301);
  t->add_double(spec("leaf_area_cm2", "Leaf area", 1, 500, "cm2", "Mean area of one leaf."),
                &Config::leaf_area_cm2, 21.2);
  t->add_int(spec("lidar_rings", "LiDAR rings", 1, 128, "", "Rings over -15..+15 deg."),
             &Config::lidar_rings, 16);
  t->add_int(spec("azimuth_steps", "Azimuth steps", 90, 7200, "", "Firings per turn."),
             &Config::azimuth_steps, 1800);
  t->add_double(spec("lidar_rate", "LiDAR rate", 1, 40, "Hz", "Turns per second."),
                &Config::lidar_rate, 10.0);
  t->add_double(spec("range_noise", "Range noise", 0, 0.5, "m", "Std of the range error."),
                &Config::range_noise, 0.02);
  t->add_double(spec("sensor_height", "Sensor height", 0.1, 3, "m", "LiDAR above the floor."),
                &Config::sensor_height, 0.75);
  t->add_double(spec("speed", "Speed", 0.05, 3, "m/s", "Constant driving speed."), &Config::speed,
                0.2);
  t->add_double(spec("duration", "Duration", 0, 3600, "s", "Driving time; 0 drives every aisle."),
                &Config::duration, 0.0);
  add_robot_params(*t, 0.004, -0.002, 0.03);
  return t;
}

GreenhouseRunConfig to_run_config(const Config& c) {
  GreenhouseRunConfig r;
  r.scene.rows = c.rows;
  r.scene.row_length = c.row_length;
  r.scene.row_height = c.row_height;
  r.scene.row_spacing = c.row_spacing;
  r.scene.plant_pitch = c.plant_pitch;
  r.scene.row_gap = c.row_gap;
  r.scene.canopy_width = c.canopy_width;
  r.scene.lad = c.lad;
  r.scene.lad_full = std::max(c.lad, 5.301);
  r.scene.leaf_area = c.leaf_area_cm2 * 1e-4;
  r.scene.seed = static_cast<std::uint64_t>(c.seed);
  r.lidar.rings = c.lidar_rings;
  r.lidar.azimuth_steps = c.azimuth_steps;
  r.lidar.rate = c.lidar_rate;
  r.lidar.range_noise = c.range_noise;
  r.sensor_height = c.sensor_height;
  r.speed = c.speed;
  r.duration = c.duration;
  r.odometry = odometry_model(c);
  r.seed = static_cast<std::uint64_t>(c.seed);
  return r;
}

}  // namespace

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_greenhouse_pipeline() {
  agrimap::pipeline::PipelineBuilder<Config> b("agrisim_greenhouse", "Simulated greenhouse",
                                               table());
  b.description(
      "The afpcp paper's greenhouse: three suspended-crop rows, a 16-ring LiDAR on a "
      "differential-drive robot driving every aisle; writes a ROS 1 bag, the true "
      "trajectory and the scene.");
  b.exports({"recording"});
  b.step({"simulate", "Simulate", 1, agrimap::pipeline::StepKind::kBatch, {}, {"recording"}},
         [](const Config& c, agrimap::pipeline::StepIO& io,
            agrimap::pipeline::Context& ctx) -> std::string {
           auto run = simulate_greenhouse(to_run_config(c), ctx);
           if (!run.ok()) return run.error();
           ctx.info("simulated " + std::to_string(run->stats.rays) + " rays, " +
                    std::to_string(run->stats.returns) + " returns");
           io.output("recording",
                     make_exportable(std::move(run->recording), parse_compression(c.compression)));
           return {};
         });
  return b.build();
}

}  // namespace agrisim
