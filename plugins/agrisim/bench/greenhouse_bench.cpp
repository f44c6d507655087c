// Benchmark of agrisim on one core, each figure against a baseline measured in the same run:
// ray-casting throughput of the greenhouse and maize runs against the real sensor's ray
// rate, and the time to write a 1-hectare UAV cloud as LAS against a plain write of the same
// number of bytes. Prints Markdown; scripts/bench.sh puts it into docs/benchmarks/agrisim.md.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "greenhouse.h"
#include "io/las/las_writer.h"
#include "lidar.h"
#include "maize_sim.h"
#include "motion.h"
#include "uav.h"

namespace agrimap::agrisim {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
// CPU time of this thread [s]: the simulator is single-threaded (Embree runs on the caller's
// thread), so on a shared, loaded machine this is what one free core would take.
double cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void greenhouse(double seconds) {
  GreenhouseConfig gc;
  const auto t_build = Clock::now();
  const Greenhouse g = build_greenhouse(gc);
  const double build_s = since(t_build);
  const Path path = Path::boustrophedon({-1.8, -0.6, 0.6, 1.8}, -0.6, 4.6);
  LidarConfig lidar;
  const double speed = 0.2;
  const SensorPoseFn pose = [&](double t) {
    const Pose2 p = path.at(t * speed);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).matrix();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x), static_cast<float>(p.y), 0.75f);
    return T;
  };
  std::mt19937_64 rng(1);
  SweepStats stats;
  const auto sweeps = static_cast<int>(seconds * lidar.rate);
  const auto t0 = Clock::now();
  const double c0 = cpu();
  for (int k = 0; k < sweeps; ++k) sweep(g.scene, lidar, pose, k / lidar.rate, rng, &stats);
  const double wall = since(t0), used = cpu() - c0;
  const double sensor_rate = lidar.rings * lidar.azimuth_steps * lidar.rate;  // rays/s
  const double rate = static_cast<double>(stats.rays) / used;
  std::printf("## Greenhouse (RS-LiDAR-16)\n\n| measure | value |\n|---|---|\n");
  std::printf("| scene | greenhouse, LAD %.3f, %zu leaves, built in %.3f s |\n", gc.lad, g.leaves,
              build_s);
  std::printf("| simulated driving | %.0f s, %d sweeps |\n", seconds, sweeps);
  std::printf("| rays cast | %.2f M (%.2f M returns) |\n", stats.rays * 1e-6, stats.returns * 1e-6);
  std::printf("| CPU time, one core (wall time) | %.2f s (%.2f s) |\n", used, wall);
  std::printf("| throughput (per CPU second) | %.2f M rays/s |\n", rate * 1e-6);
  std::printf("| baseline: RS-LiDAR-16 ray rate | %.3f M rays/s |\n", sensor_rate * 1e-6);
  std::printf("| ratio (faster than real time) | %.1fx |\n\n", rate / sensor_rate);
}

void maize(double seconds) {
  MaizeRunConfig c;
  c.duration = seconds;
  c.lidar.tilt = 0.0;  // untilted, as docs/benchmarks/agrisim.md reports (the default is -10)
  agrimap::pipeline::Context ctx;
  const auto t0 = Clock::now();
  const double c0 = cpu();
  auto run = simulate_maize(c, ctx);
  const double total = cpu() - c0, wall = since(t0);
  if (!run.ok()) {
    std::printf("maize failed: %s\n", run.error().c_str());
    return;
  }
  // The leaves' per-sweep rebuild, timed alone, is what the run spends besides casting.
  Scene leaves;
  const double c1 = cpu();
  for (int k = 0; k < 10; ++k) run->field->leaves_at(0.1 * k, &leaves);
  const double rebuild = (cpu() - c1) / 10.0;
  const std::size_t sweeps = run->recording.bag.clouds.at("/rslidar_points").size();
  const double cast = total - rebuild * static_cast<double>(sweeps);
  const double sensor_rate = c.lidar.rings * c.lidar.azimuth_steps * c.lidar.rate;
  const double rate = static_cast<double>(run->stats.rays) / cast;
  std::printf("## Maize, 48 days (RS-LiDAR-32)\n\n| measure | value |\n|---|---|\n");
  std::printf("| scene | %d rows x %.0f m, %zu plants, %zu leaf discs, %zu terrain triangles |\n",
              c.field.rows, c.field.row_length, run->field->plants.size(), run->leaf_discs,
              run->field->fixed.triangle_count());
  std::printf("| simulated driving | %.0f s, %zu sweeps, tilt %.0f deg |\n", seconds, sweeps,
              c.lidar.tilt);
  std::printf("| rays cast | %.2f M (%.2f M returns, %.0f per sweep) |\n", run->stats.rays * 1e-6,
              run->stats.returns * 1e-6, static_cast<double>(run->stats.returns) / sweeps);
  std::printf(
      "| CPU time, one core (wall time) | %.2f s (%.2f s), of which %.1f ms per sweep rebuild the "
      "leaves |\n",
      total, wall, rebuild * 1e3);
  std::printf("| throughput, casting (per CPU second) | %.2f M rays/s |\n", rate * 1e-6);
  std::printf("| throughput, whole run (per CPU second) | %.2f M rays/s |\n",
              run->stats.rays / total * 1e-6);
  std::printf("| baseline: RS-LiDAR-32 ray rate | %.3f M rays/s |\n", sensor_rate * 1e-6);
  std::printf("| ratio, whole run (faster than real time) | %.1fx |\n\n",
              run->stats.rays / total / sensor_rate);
}

void uav() {
  UavConfig c;
  c.area_ha = 1.0;
  c.row_length = 100.0;
  agrimap::pipeline::Context ctx;
  const double c0 = cpu();
  auto s = simulate_uav(c, ctx);
  const double sim = cpu() - c0;
  if (!s.ok()) {
    std::printf("uav failed: %s\n", s.error().c_str());
    return;
  }
  const auto dir = std::filesystem::temp_directory_path() / "agrisim_bench";
  std::filesystem::create_directories(dir);
  agrimap::io::LasWriteOptions o;
  o.epsg = c.epsg;
  const auto t1 = Clock::now();
  const double c1 = cpu();
  const auto st = agrimap::io::write_las((dir / "uav.las").string(), s->cloud, o);
  const double las = since(t1), las_cpu = cpu() - c1;
  const auto bytes = std::filesystem::file_size(dir / "uav.las");
  // Baseline: the same number of bytes from memory to a file, in 4 MB writes.
  std::vector<char> block(4 << 20, 'x');
  const auto t2 = Clock::now();
  const double c2 = cpu();
  {
    std::ofstream out(dir / "plain.bin", std::ios::binary);
    for (std::uintmax_t done = 0; done < bytes; done += block.size()) {
      out.write(block.data(),
                static_cast<std::streamsize>(std::min<std::uintmax_t>(block.size(), bytes - done)));
    }
  }
  const double plain = since(t2), plain_cpu = cpu() - c2;
  std::filesystem::remove_all(dir);
  const double n = static_cast<double>(s->cloud.frame.cloud->size());
  std::printf(
      "## UAV survey, 1 ha of berry rows, LAS 1.4 write\n\n| measure | value |\n|---|---|\n");
  std::printf("| scene | %zu rows x %.0f m, surveyed %.0f m2, %.2f M points (%.0f points/m2) |\n",
              s->rows, c.row_length, s->surveyed_area, n * 1e-6, n / s->surveyed_area);
  std::printf("| simulation (scene + survey rays), CPU time | %.2f s (%.2f M points/s) |\n", sim,
              n / sim * 1e-6);
  std::printf(
      "| LAS write%s, wall (CPU) | %.2f s (%.2f s): %.2f M points/s, %.0f MB/s, %.0f MB |\n",
      st.ok() ? "" : " FAILED", las, las_cpu, n / las * 1e-6, bytes / las * 1e-6, bytes * 1e-6);
  std::printf(
      "| baseline: plain write of the same bytes, wall (CPU) | %.2f s (%.2f s), %.0f MB/s |\n",
      plain, plain_cpu, bytes / plain * 1e-6);
  std::printf("| ratio, LAS / plain write, wall (CPU) | %.2f (%.2f) |\n", las / plain,
              las_cpu / plain_cpu);
}

}  // namespace
}  // namespace agrimap::agrisim

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;  // simulated greenhouse driving
  agrimap::agrisim::greenhouse(seconds);
  agrimap::agrisim::maize(std::min(seconds, 30.0));
  agrimap::agrisim::uav();
  return 0;
}
