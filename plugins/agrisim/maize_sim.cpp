#include "maize_sim.h"

#include <cmath>

namespace agrimap::agrisim {
namespace {

nlohmann::json describe(const MaizeRunConfig& c, const MaizeField& f, double length) {
  nlohmann::json plants = nlohmann::json::array();
  for (const auto& p : f.plants) {
    plants.push_back({{"id", p.id},
                      {"row", p.row},
                      {"x", p.x},
                      {"y", p.y},
                      {"z", p.z},
                      {"stalk_radius", p.stalk_radius},
                      {"stalk_height", p.stalk_height},
                      {"height", p.height},
                      {"leaves", p.leaves.size()}});
  }
  nlohmann::json bumps = nlohmann::json::array();
  for (const auto& b : f.bumps) {
    bumps.push_back({{"x", b.x}, {"y", b.y}, {"height", b.height}, {"sigma", b.sigma}});
  }
  const StageShape s = stage_shape(c.field.stage);
  return {
      {"scene", "maize"},
      {"frames",
       {{"map", "world; ground height z = ground(x, y)"},
        {"odom", "wheel odometry (planar)"},
        {"base_link", "robot on the ground, pitched and rolled with it"},
        {"rslidar", "LiDAR, tilted"}}},
      {"growth_days", growth_days(c.field.stage)},
      {"stage",
       {{"mean_height", s.height},
        {"stalk_radius", s.stalk_radius},
        {"leaves", s.leaves},
        {"leaf_length", s.leaf_length},
        {"leaf_width", s.leaf_width}}},
      {"rows", f.row_y},
      {"row_length", c.field.row_length},
      {"plant_spacing", c.field.plant_spacing},
      {"plants", plants},
      {"ground",
       {{"formula", "z = slope_along x + slope_across y + sum height exp(-|p - c|^2 / 2 sigma^2)"},
        {"slope_along", c.field.slope_along},
        {"slope_across", c.field.slope_across},
        {"bumps", bumps},
        {"extent", {f.x_min, f.y_min, f.x_max, f.y_max}}}},
      {"labels", {{"1", "ground"}, {"4", "stalk"}, {"5", "leaf"}}},
      {"label_fields", {{"label", "uint8 class"}, {"plant_id", "uint32, 0 for ground"}}},
      {"wind", c.field.wind},
      {"speed", c.speed},
      {"path_length", length},
      {"sensor_height", c.sensor_height},
      {"lidar",
       {{"rings", c.lidar.rings},
        {"elevation", {c.lidar.elevation_min, c.lidar.elevation_max}},
        {"azimuth_steps", c.lidar.azimuth_steps},
        {"rate", c.lidar.rate},
        {"range", {c.lidar.range_min, c.lidar.range_max}},
        {"range_noise", c.lidar.range_noise},
        {"tilt", c.lidar.tilt}}},
      {"ground_truth", {{"rate", c.gnss_rate}, {"noise", c.gnss_noise}}},
      {"topics", {{"cloud", "/rslidar_points"}, {"odometry", "/odom"}}},
      {"seed", c.seed}};
}

}  // namespace

LidarConfig rs_lidar_32(double tilt) {
  LidarConfig l;
  l.rings = 32;
  l.elevation_min = -25.0;
  l.elevation_max = 15.0;
  l.azimuth_steps = 1800;
  l.rate = 10.0;
  l.range_min = 0.4;
  l.range_max = 200.0;
  l.range_noise = 0.02;
  l.tilt = tilt;
  return l;
}

Eigen::Isometry3d pose_on_terrain(const MaizeField& f, const Pose2& p) {
  const double ahead = 0.35, aside = 0.25;  // half wheelbase, half track [m]
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double g_fwd =
      (f.ground(p.x + ahead * c, p.y + ahead * s) - f.ground(p.x - ahead * c, p.y - ahead * s)) /
      (2 * ahead);
  const double g_left =
      (f.ground(p.x - aside * s, p.y + aside * c) - f.ground(p.x + aside * s, p.y - aside * c)) /
      (2 * aside);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Nose up on a rising slope is a negative rotation about y; left side up a positive one
  // about x.
  T.linear() = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-std::atan(g_fwd), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(std::atan(g_left), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, f.ground(p.x, p.y));
  return T;
}

agrimap::Expected<MaizeRun> simulate_maize(const MaizeRunConfig& c,
                                           agrimap::pipeline::Context& ctx) {
  if (c.passes < 1 || c.passes > c.field.rows - 1) {
    return agrimap::Error{"passes must be between 1 and rows - 1 (" +
                          std::to_string(c.field.rows - 1) + "), got " + std::to_string(c.passes)};
  }
  MaizeRun run;
  auto field = std::make_shared<const MaizeField>(build_maize_field(c.field));
  run.field = field;
  const MaizeField& f = *field;
  // The middle lanes between adjacent rows.
  std::vector<double> aisles;
  const int first = (c.field.rows - 1 - c.passes) / 2;
  for (int i = first; i < first + c.passes; ++i)
    aisles.push_back(0.5 * (f.row_y[i] + f.row_y[i + 1]));
  const auto path =
      std::make_shared<const Path>(Path::boustrophedon(aisles, -1.0, c.field.row_length + 1.0));
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(*path, c.speed, c.odometry, c.seed + 1, &truth, &odom);
  const double full = path->length() / c.speed;
  const double duration = c.duration > 0 ? std::min(c.duration, full) : full;
  const double t0 = c.time_offset, speed = c.speed;

  SimRecording& rec = run.recording;
  rec.bag_name = "maize.bag";
  add_motion(truth, odom, t0, duration, &rec);
  run.base = [field, path, full, speed](double t) {
    return pose_on_terrain(*field, path->at(std::min(t, full) * speed));
  };
  run.base_to_sensor = Eigen::Isometry3d::Identity();
  run.base_to_sensor.translation().z() = c.sensor_height;
  run.base_to_sensor.linear() = tilt_rotation(c.lidar.tilt).cast<double>();
  rec.bag.tf_static.push_back({t0, "base_link", "rslidar", run.base_to_sensor});

  // Ground truth: the true 3D base pose at the GNSS rate, optionally with position noise.
  rec.truth.poses.clear();
  std::mt19937_64 gnss_rng(c.seed + 3);
  std::normal_distribution<double> gn(0.0, 1.0);
  const auto fixes = static_cast<std::size_t>(std::floor(duration * c.gnss_rate + 1e-9));
  for (std::size_t i = 0; i <= fixes; ++i) {
    const double t = i / c.gnss_rate;
    Eigen::Isometry3d T = run.base(t);
    if (c.gnss_noise > 0)
      T.translation() += c.gnss_noise * Eigen::Vector3d(gn(gnss_rng), gn(gnss_rng), gn(gnss_rng));
    rec.truth.poses.push_back({t0 + t, T});
  }

  const float h = static_cast<float>(c.sensor_height);
  const SensorPoseFn mount = [&](double t) {
    Eigen::Isometry3f T = run.base(t).cast<float>();
    T.translation() += T.linear().col(2) * h;
    return T;
  };
  std::mt19937_64 rng(c.seed + 2);
  Scene leaves;
  const double period = 1.0 / c.lidar.rate;
  const auto sweeps = static_cast<std::size_t>(std::floor(duration / period));
  auto& clouds = rec.bag.clouds["/rslidar_points"];
  std::vector<std::pair<Cls, std::uint32_t>> labels;
  for (std::size_t k = 0; k < sweeps; ++k) {
    if (ctx.cancelled()) return agrimap::Error{"simulation cancelled"};
    f.leaves_at(k * period, &leaves);
    run.leaf_discs = leaves.disc_count();
    labels.clear();
    agrimap::PointCloudFrame frame;
    frame.stamp = t0 + k * period;
    frame.frame_id = "rslidar";
    frame.fields = {"x", "y", "z", "intensity", "ring", "time", "label", "plant_id"};
    frame.cloud = std::make_shared<const agrimap::Cloud>(
        sweep({&f.fixed, &leaves}, c.lidar, mount, k * period, rng, &run.stats, &labels));
    frame.labels.reserve(labels.size());
    frame.instances.reserve(labels.size());
    for (const auto& [cls, id] : labels) {
      frame.labels.push_back(static_cast<std::uint8_t>(cls));
      frame.instances.push_back(id);
    }
    clouds.push_back(std::move(frame));
    ctx.progress(static_cast<double>(k + 1) / static_cast<double>(sweeps), "sweep");
  }
  rec.description = describe(c, f, path->length());
  rec.description["sweeps"] = sweeps;
  rec.description["rays"] = run.stats.rays;
  rec.description["returns"] = run.stats.returns;
  rec.description["leaf_discs"] = run.leaf_discs;
  return run;
}

}  // namespace agrimap::agrisim
