#include "orchard_pipeline.h"

#include <cmath>

#include "laser2d.h"
#include "motion.h"
#include "orchard.h"

namespace agrisim {
namespace {

using agrimap::pipeline::ParamTable;

struct Config : RobotSimParams {
  std::string variant;
  double row_length, lane_width, plant_spacing, missing_plants, mount_height;
  double speed, fov, resolution, laser_rate, range_max, range_noise;
  bool odometry;
};

std::shared_ptr<const ParamTable<Config>> table() {
  auto t = std::make_shared<ParamTable<Config>>();
  const std::vector<std::string> s{"simulate"};
  const auto spec = sim_param;
  t->add_enum({"variant", "Crop", {}, {}, {}, {}, "", "Apple orchard or vineyard.", {}, s},
              &Config::variant, "apple", {"apple", "vineyard"});
  t->add_double(spec("row_length", "Row length", 2, 200, "m", "The paper drives 16 or 32 m."),
                &Config::row_length, 16.0);
  t->add_double(spec("lane_width", "Lane width", 1, 8, "m", "Row centre to row centre."),
                &Config::lane_width, 3.0);
  t->add_double(spec("plant_spacing", "Plant spacing", 0.3, 5, "m", "Along the row."),
                &Config::plant_spacing, 1.0);
  t->add_double(spec("missing_plants", "Missing plants", 0, 0.9, "", "Share of gaps."),
                &Config::missing_plants, 0.05);
  t->add_double(spec("mount_height", "Laser height", 0.1, 2.5, "m",
                     "0.4 m sees trunks, 1.2 m the canopy (the paper's two mountings)."),
                &Config::mount_height, 0.4);
  t->add_double(spec("speed", "Speed", 0.05, 3, "m/s", "Constant driving speed."), &Config::speed,
                0.5);
  t->add_double(spec("fov", "Field of view", 10, 360, "deg", "SICK TiM310: 270 deg."), &Config::fov,
                270.0);
  t->add_double(spec("resolution", "Angular step", 0.1, 5, "deg", "Between beams."),
                &Config::resolution, 1.0);
  t->add_double(spec("laser_rate", "Scan rate", 1, 100, "Hz", "Scans per second."),
                &Config::laser_rate, 15.0);
  t->add_double(spec("range_max", "Maximum range", 0.5, 100, "m", "TiM310: 4 m."),
                &Config::range_max, 4.0);
  t->add_double(spec("range_noise", "Range noise", 0, 0.5, "m", "Std of the range error."),
                &Config::range_noise, 0.02);
  t->add_bool({"odometry",
               "Record odometry",
               {},
               {},
               {},
               {},
               "",
               "Also record noisy wheel odometry on /odom.",
               {},
               s},
              &Config::odometry, true);
  add_robot_params(*t, 0.01, -0.005, 0.05);
  return t;
}

std::string simulate(const Config& c, agrimap::pipeline::StepIO& io,
                     agrimap::pipeline::Context& ctx) {
  OrchardConfig oc;
  oc.variant = c.variant;
  oc.row_length = c.row_length;
  oc.lane_width = c.lane_width;
  oc.plant_spacing = c.plant_spacing;
  oc.missing_plants = c.missing_plants;
  oc.seed = static_cast<std::uint64_t>(c.seed);
  const Orchard o = build_orchard(oc);
  const Path path = Path::boustrophedon({o.lane_y}, -1.0, c.row_length + 1.0);
  const OdometryModel om = odometry_model(c);
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(path, c.speed, om, oc.seed + 1, &truth, &odom);
  const double duration = path.length() / c.speed, t0 = 1000.0;
  SimRecording rec;
  rec.bag_name = "orchard.bag";
  add_motion(truth, odom, t0, duration, &rec);
  if (!c.odometry) {
    rec.bag.odometry.clear();
    rec.bag.tf.clear();
  }
  rec.bag.tf_static.push_back({t0, "base_link", "laser", planar(0, 0, 0, c.mount_height)});
  Laser2dConfig lc;
  lc.fov = c.fov, lc.resolution = c.resolution, lc.rate = c.laser_rate;
  lc.range_max = c.range_max, lc.range_noise = c.range_noise;
  const float h = static_cast<float>(c.mount_height);
  const SensorPoseFn pose = [&](double t) {
    const Pose2 p = path.at(std::min(t, duration) * c.speed);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).matrix();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x), static_cast<float>(p.y), h);
    return T;
  };
  std::mt19937_64 rng(oc.seed + 2);
  const auto scans = static_cast<std::size_t>(std::floor(duration * c.laser_rate));
  auto& out = rec.bag.scans["/scan"];
  for (std::size_t k = 0; k < scans; ++k) {
    if (ctx.cancelled()) return "simulation cancelled";
    agrimap::LaserScan s = scan2d(o.scene, lc, pose, k / c.laser_rate, rng);
    s.stamp += t0;
    s.frame_id = "laser";
    out.push_back(std::move(s));
    ctx.progress(static_cast<double>(k + 1) / static_cast<double>(scans), "scan");
  }
  rec.description = {{"scene", "orchard"},
                     {"variant", c.variant},
                     {"row_length", c.row_length},
                     {"lane_width", c.lane_width},
                     {"lane_y", o.lane_y},
                     {"plants", o.plants},
                     {"mount_height", c.mount_height},
                     {"speed", c.speed},
                     {"scans", scans},
                     {"seed", c.seed},
                     {"topics", {{"scan", "/scan"}, {"odometry", c.odometry ? "/odom" : ""}}}};
  ctx.info("simulated " + std::to_string(scans) + " scans past " + std::to_string(o.plants) +
           " plants");
  io.output("recording", make_exportable(std::move(rec), parse_compression(c.compression)));
  return {};
}

}  // namespace

std::shared_ptr<const agrimap::pipeline::PipelineDef> make_orchard_pipeline() {
  agrimap::pipeline::PipelineBuilder<Config> b("agrisim_orchard", "Simulated orchard row", table());
  b.description(
      "Apple or vineyard rows either side of a lane, a planar laser at 0.4 or 1.2 m, "
      "optional noisy odometry; writes a ROS 1 bag and the true trajectory.");
  b.exports({"recording"});
  b.step({"simulate", "Simulate", 1, agrimap::pipeline::StepKind::kBatch, {}, {"recording"}},
         simulate);
  return b.build();
}

}  // namespace agrisim
