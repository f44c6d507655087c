#include "orchard_sim.h"

#include <cmath>
#include <random>

namespace agrimap::agrisim {

Expected<OrchardRun> simulate_orchard(const OrchardRunConfig& c, pipeline::Context& ctx) {
  const Orchard o = build_orchard(c.scene);
  const Path path = Path::boustrophedon({o.lane_y}, -1.0, c.scene.row_length + 1.0);
  std::vector<TruthSample> truth;
  std::vector<OdomSample> odom;
  simulate_motion(path, c.speed, c.odometry, c.seed + 1, &truth, &odom);
  const double duration = path.length() / c.speed, t0 = c.time_offset;
  OrchardRun run;
  run.plants = o.plants;
  SimRecording& rec = run.recording;
  rec.bag_name = "orchard.bag";
  add_motion(truth, odom, t0, duration, &rec);
  if (!c.record_odometry) {
    rec.bag.odometry.clear();
    rec.bag.tf.clear();
  }
  rec.bag.tf_static.push_back({t0, "base_link", "laser", planar(0, 0, 0, c.mount_height)});
  const SensorPoseFn pose = sensor_on_path(path, c.speed, duration, c.mount_height);
  std::mt19937_64 rng(c.seed + 2);
  run.scans = static_cast<std::size_t>(std::floor(duration * c.laser.rate));
  auto& out = rec.bag.scans["/scan"];
  for (std::size_t k = 0; k < run.scans; ++k) {
    if (ctx.cancelled()) return Error{"simulation cancelled"};
    LaserScan s = scan2d(o.scene, c.laser, pose, k / c.laser.rate, rng);
    s.stamp += t0;
    s.frame_id = "laser";
    out.push_back(std::move(s));
    ctx.progress(static_cast<double>(k + 1) / static_cast<double>(run.scans), "scan");
  }
  rec.description = {
      {"scene", "orchard"},
      {"variant", c.scene.variant},
      {"row_length", c.scene.row_length},
      {"lane_width", c.scene.lane_width},
      {"lane_y", o.lane_y},
      {"plants", o.plants},
      {"mount_height", c.mount_height},
      {"speed", c.speed},
      {"scans", run.scans},
      {"seed", c.seed},
      {"topics", {{"scan", "/scan"}, {"odometry", c.record_odometry ? "/odom" : ""}}}};
  return run;
}

}  // namespace agrimap::agrisim
