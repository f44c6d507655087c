#include "greenhouse_sim.h"

#include <cmath>

namespace agrimap::agrisim {
namespace {

nlohmann::json describe(const GreenhouseRunConfig& c, const Greenhouse& g, double length) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : g.rows) {
    rows.push_back(
        {{"y", r.y}, {"x_min", r.x_min}, {"x_max", r.x_max}, {"half_width", r.half_width}});
  }
  return {
      {"scene", "greenhouse"},
      {"frames",
       {{"map", "world, floor at z = 0"},
        {"odom", "wheel odometry"},
        {"base_link", "robot"},
        {"rslidar", "LiDAR"}}},
      {"rows", rows},
      {"row_gap", c.scene.row_gap},
      {"lad", c.scene.lad},
      {"leaves", g.leaves},
      {"walls", {{"x_min", g.x_min}, {"x_max", g.x_max}, {"y_min", g.y_min}, {"y_max", g.y_max}}},
      {"speed", c.speed},
      {"path_length", length},
      {"sensor_height", c.sensor_height},
      {"lidar",
       {{"rings", c.lidar.rings},
        {"azimuth_steps", c.lidar.azimuth_steps},
        {"rate", c.lidar.rate},
        {"range_noise", c.lidar.range_noise}}},
      {"topics", {{"cloud", "/rslidar_points"}, {"odometry", "/odom"}}},
      {"seed", c.seed}};
}

}  // namespace

std::vector<double> aisles_of(const Greenhouse& g, double row_spacing) {
  std::vector<double> aisles{g.rows.front().y - 0.5 * row_spacing};
  for (const auto& r : g.rows) aisles.push_back(r.y + 0.5 * row_spacing);
  return aisles;
}

agrimap::Expected<GreenhouseRun> simulate_greenhouse(const GreenhouseRunConfig& c,
                                                     agrimap::pipeline::Context& ctx) {
  GreenhouseRun run;
  SimRecording& rec = run.recording;
  rec.bag_name = "greenhouse.bag";
  const Greenhouse g = build_greenhouse(c.scene);
  const Path path =
      Path::boustrophedon(aisles_of(g, c.scene.row_spacing), -0.6, c.scene.row_length + 0.6);
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(path, c.speed, c.odometry, c.seed + 1, &truth, &odom);
  const double full = path.length() / c.speed;
  const double duration = c.duration > 0 ? std::min(c.duration, full) : full;
  const double t0 = c.time_offset;

  add_motion(truth, odom, t0, duration, &rec);
  rec.bag.tf_static.push_back({t0, "base_link", "rslidar", planar(0.0, 0.0, 0.0, c.sensor_height)});

  const SensorPoseFn sensor = sensor_on_path(path, c.speed, full, c.sensor_height);
  std::mt19937_64 rng(c.seed + 2);
  const double period = 1.0 / c.lidar.rate;
  const auto sweeps = static_cast<std::size_t>(std::floor(duration / period));
  auto& clouds = rec.bag.clouds["/rslidar_points"];
  for (std::size_t k = 0; k < sweeps; ++k) {
    if (ctx.cancelled()) return agrimap::Error{"simulation cancelled"};
    agrimap::PointCloudFrame f;
    f.stamp = t0 + k * period;
    f.frame_id = "rslidar";
    f.fields = {"x", "y", "z", "intensity", "ring", "time"};
    f.cloud = std::make_shared<const agrimap::Cloud>(
        sweep(g.scene, c.lidar, sensor, k * period, rng, &run.stats));
    clouds.push_back(std::move(f));
    ctx.progress(static_cast<double>(k + 1) / static_cast<double>(sweeps), "sweep");
  }
  rec.description = describe(c, g, path.length());
  rec.description["sweeps"] = sweeps;
  rec.description["rays"] = run.stats.rays;
  rec.description["returns"] = run.stats.returns;
  return run;
}

}  // namespace agrimap::agrisim
