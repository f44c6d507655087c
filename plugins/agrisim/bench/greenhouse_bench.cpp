// Benchmark: ray-casting throughput of the greenhouse simulation on one core, against the
// sensor's own ray rate (the real-time baseline) measured in the same run. Prints a Markdown
// table; scripts/bench.sh puts it into docs/benchmarks/agrisim.md.
#include <chrono>
#include <cstdio>

#include "greenhouse.h"
#include "lidar.h"
#include "motion.h"

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;  // simulated driving time
  agrisim::GreenhouseConfig gc;
  const auto t_build = Clock::now();
  const agrisim::Greenhouse g = agrisim::build_greenhouse(gc);
  const double build_s = std::chrono::duration<double>(Clock::now() - t_build).count();
  const agrisim::Path path = agrisim::Path::boustrophedon({-1.8, -0.6, 0.6, 1.8}, -0.6, 4.6);
  agrisim::LidarConfig lidar;
  const double speed = 0.2;
  const agrisim::SensorPoseFn pose = [&](double t) {
    const agrisim::Pose2 p = path.at(t * speed);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).matrix();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x), static_cast<float>(p.y), 0.75f);
    return T;
  };
  std::mt19937_64 rng(1);
  agrisim::SweepStats stats;
  const auto sweeps = static_cast<int>(seconds * lidar.rate);
  const auto t0 = Clock::now();
  for (int k = 0; k < sweeps; ++k)
    agrisim::sweep(g.scene, lidar, pose, k / lidar.rate, rng, &stats);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double sensor_rate = lidar.rings * lidar.azimuth_steps * lidar.rate;  // rays/s
  const double rate = static_cast<double>(stats.rays) / wall;
  std::printf("| measure | value |\n|---|---|\n");
  std::printf("| scene | greenhouse, LAD %.3f, %zu leaves, built in %.3f s |\n", gc.lad, g.leaves,
              build_s);
  std::printf("| simulated driving | %.0f s, %d sweeps |\n", seconds, sweeps);
  std::printf("| rays cast | %.2f M (%.2f M returns) |\n", stats.rays * 1e-6, stats.returns * 1e-6);
  std::printf("| wall time, one core | %.2f s |\n", wall);
  std::printf("| throughput | %.2f M rays/s |\n", rate * 1e-6);
  std::printf("| baseline: RS-LiDAR-16 ray rate | %.3f M rays/s |\n", sensor_rate * 1e-6);
  std::printf("| ratio (faster than real time) | %.1fx |\n", rate / sensor_rate);
  return 0;
}
