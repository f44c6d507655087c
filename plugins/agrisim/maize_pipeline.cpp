#include "maize_pipeline.h"

#include "maize_sim.h"

namespace agrisim {
namespace {

using agrimap::pipeline::ParamTable;

struct Config : RobotSimParams {
  std::string growth_days;
  int rows, passes, azimuth_steps;
  double row_length, headland, row_spacing, plant_spacing, slope_along, slope_across, bumps,
      bump_height, wind, tilt, sensor_height, range_noise, speed, duration, gnss_rate, gnss_noise;
};

std::shared_ptr<const ParamTable<Config>> table() {
  auto t = std::make_shared<ParamTable<Config>>();
  const auto spec = sim_param;
  t->add_enum({"growth_days",
               "Growth stage",
               {},
               {},
               {},
               {},
               "days",
               "Days after sowing: mean plant height 0.40 / 0.73 / 0.82 / 2.12 m.",
               {},
               {"simulate"}},
              &Config::growth_days, "48", {"20", "48", "60", "95"});
  t->add_int(spec("rows", "Maize rows", 2, 60, "", "Number of rows."), &Config::rows, 10);
  t->add_double(spec("row_length", "Row length", 1, 500, "m", "Along the rows."),
                &Config::row_length, 20.0);
  t->add_double(spec("headland", "Headland", 0.5, 100, "m",
                     "Bare ground beyond the row ends and the outer rows."),
                &Config::headland, 8.0);
  t->add_double(spec("row_spacing", "Row spacing", 0.3, 2, "m", "Row centre to row centre."),
                &Config::row_spacing, 0.6);
  t->add_double(spec("plant_spacing", "Plant spacing", 0.05, 2, "m", "Along the row."),
                &Config::plant_spacing, 0.25);
  t->add_double(spec("slope_along", "Slope along rows", -0.3, 0.3, "", "dz/dx of the ground."),
                &Config::slope_along, 0.02);
  t->add_double(spec("slope_across", "Slope across rows", -0.3, 0.3, "", "dz/dy of the ground."),
                &Config::slope_across, 0.01);
  t->add_double(spec("bumps", "Bumps", 0, 100, "1/100 m2", "Bumps and hollows per 100 m2."),
                &Config::bumps, 4.0);
  t->add_double(spec("bump_height", "Bump height", 0, 1, "m", "Mean bump amplitude."),
                &Config::bump_height, 0.08);
  t->add_double(spec("wind", "Wind sway", 0, 0.5, "m", "Leaf-tip sway amplitude."), &Config::wind,
                0.05);
  t->add_double(spec("tilt", "LiDAR tilt", -15, 0, "deg", "Mounting pitch; down is negative."),
                &Config::tilt, -10.0);
  t->add_double(spec("sensor_height", "Sensor height", 0.3, 3, "m", "LiDAR above the ground."),
                &Config::sensor_height, 1.2);
  t->add_int(spec("azimuth_steps", "Azimuth steps", 90, 7200, "",
                  "Firings per turn (RS-LiDAR-32: 1800 at 10 Hz)."),
             &Config::azimuth_steps, 1800);
  t->add_double(spec("range_noise", "Range noise", 0, 0.5, "m", "Std of the range error."),
                &Config::range_noise, 0.02);
  t->add_double(spec("speed", "Speed", 0.05, 3, "m/s", "Constant driving speed."), &Config::speed,
                0.5);
  t->add_int(spec("passes", "Passes", 1, 59, "", "Lanes driven (the middle ones)."),
             &Config::passes, 2);
  t->add_double(spec("duration", "Duration", 0, 3600, "s", "Driving time; 0 drives every pass."),
                &Config::duration, 0.0);
  t->add_double(spec("gnss_rate", "GNSS rate", 1, 100, "Hz", "Ground-truth pose rate."),
                &Config::gnss_rate, 10.0);
  t->add_double(spec("gnss_noise", "GNSS noise", 0, 1, "m", "Std of the ground-truth position."),
                &Config::gnss_noise, 0.0);
  add_robot_params(*t, 0.004, -0.002, 0.03);
  return t;
}

std::string simulate(const Config& c, agrimap::pipeline::StepIO& io,
                     agrimap::pipeline::Context& ctx) {
  auto stage = parse_growth_stage(c.growth_days);
  if (!stage.ok()) return stage.error();
  MaizeRunConfig r;
  r.field.stage = *stage;
  r.field.rows = c.rows;
  r.field.row_length = c.row_length;
  r.field.headland = c.headland;
  r.field.row_spacing = c.row_spacing;
  r.field.plant_spacing = c.plant_spacing;
  r.field.slope_along = c.slope_along;
  r.field.slope_across = c.slope_across;
  r.field.bumps_per_100m2 = c.bumps;
  r.field.bump_height = c.bump_height;
  r.field.wind = c.wind;
  r.field.seed = static_cast<std::uint64_t>(c.seed);
  r.lidar.tilt = c.tilt;
  r.lidar.azimuth_steps = c.azimuth_steps;
  r.lidar.range_noise = c.range_noise;
  r.sensor_height = c.sensor_height;
  r.speed = c.speed;
  r.passes = c.passes;
  r.duration = c.duration;
  r.gnss_rate = c.gnss_rate;
  r.gnss_noise = c.gnss_noise;
  r.odometry = odometry_model(c);
  r.seed = static_cast<std::uint64_t>(c.seed);
  auto run = simulate_maize(r, ctx);
  if (!run.ok()) return run.error();
  ctx.info("simulated " + std::to_string(run->stats.rays) + " rays, " +
           std::to_string(run->stats.returns) + " returns, " +
           std::to_string(run->field->plants.size()) + " plants");
  io.output("recording",
            make_exportable(std::move(run->recording), parse_compression(c.compression)));
  return {};
}

}  // namespace

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_maize_pipeline() {
  agrimap::pipeline::PipelineBuilder<Config> b("agrisim_maize", "Simulated maize field", table());
  b.description(
      "The semantic-LOAM paper's maize field: rows at 20-95 days of growth on uneven ground, "
      "a tilted 32-ring LiDAR at 1.2 m driving the lanes at 0.5 m/s, leaves swaying in the "
      "wind; writes a ROS 1 bag whose points carry their true class and plant id, the "
      "GNSS-like true trajectory and the scene.");
  b.exports({"recording"});
  b.step({"simulate", "Simulate", 1, agrimap::pipeline::StepKind::kBatch, {}, {"recording"}},
         simulate);
  return b.build();
}

}  // namespace agrisim
