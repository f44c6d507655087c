// Parts (c) real 2D laser data and (d) speed of the AF-PCP benchmark.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bench_runs.h"
#include "bench_scenes.h"
#include "eval/trajectory.h"
#include "pipelines.h"
#include "shipped_presets.h"

namespace agrimap::afpcp::bench {
namespace {

namespace fs = std::filesystem;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void log(const std::string& s) { std::cerr << "afpcp_bench: " << s << std::endl; }

struct RealRun {
  const char* name;
  const char* file;  // under the data folder
  pipeline::ParamValues params;
  const char* reference;  // stream of reference poses, or nullptr
  const char* note;
};

// A shipped preset's values (the bench runs what `--preset` runs); a broken preset stops it.
pipeline::ParamValues preset(const std::string& name, const pipeline::ParamValues& overrides = {}) {
  auto v = shipped_scan_preset(AGRIMAP_PRESET_DIR, name, overrides);
  if (!v.ok()) {
    std::cerr << "afpcp_bench: " << v.error() << "\n";
    std::exit(2);
  }
  return *v;
}

}  // namespace

std::string real_data_section(const BenchOptions& o) {
  const RealRun runs[] = {
      {"intel", "laser2d/carmen/intel-corrected.log.gz", preset("carmen-keyframes"),
       "reference_pose", "CARMEN, scan-only, likelihood σ 0.15 m, B&B 1.5 m / 45°, range 30 m"},
      {"freiburg_campus", "laser2d/carmen/freiburg-campus-corrected.log.gz",
       preset("carmen-keyframes-0.5deg", {{"range_max", 50.0}, {"csm_angular_window", 45.0}}),
       "reference_pose", "CARMEN, scan-only, likelihood σ 0.075 m, B&B 1.5 m / 45°, range 50 m"},
      {"csail", "laser2d/carmen/csail-corrected.log.gz", preset("carmen-keyframes-0.5deg"),
       "reference_pose", "CARMEN, scan-only, likelihood σ 0.075 m, B&B 1.5 m / 90°, range 30 m"},
      {"breezyslam_exp1", "laser2d/breezyslam/exp1.dat", {}, nullptr, "wheel odometry"},
      {"ccny",
       "bags/ccny_laser_scan_matcher_demo.bag",
       {{"use_odometry", false}},
       nullptr,
       "ROS 1 bag, scan-only (10 Hz, default window)"},
  };
  std::ostringstream md;
  md << "## (c) Real 2D laser data\n\n"
     << "`cartographer2d_scan` (the same local and global SLAM, no cloud stages). The CARMEN "
        "logs' corrected poses are the reference: they sit in the `reference_pose` stream, "
        "which the pipeline does not read (its inputs are `scan` and the optional `odom`). "
        "Their ODOM lines are not independent odometry: past the first seconds they follow "
        "the corrected poses within 6 cm on average (Intel; Freiburg 6 cm, max 1.2 m) "
        "without drifting, so these runs switch odometry off (`use_odometry` false) and are "
        "scan-only. APE after SE(2) alignment [m].\n\n"
     << "| data | input | scans | poses | wall [s] | data [s] | APE RMSE | APE mean | APE max "
        "| map |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& r : runs) {
    const std::string path = o.data + "/" + r.file;
    if (!fs::exists(path)) {
      md << "| " << r.name << " | " << path << " missing | | | | | | | | |\n";
      continue;
    }
    log(std::string("running cartographer2d_scan on ") + r.name);
    auto run = run_pipeline(make_scan_pipeline(), path, r.params);
    if (!run.ok()) {
      md << "| " << r.name << " | failed: " << run.error() << " | | | | | | | | |\n";
      continue;
    }
    std::string ape = " | | ";
    if (r.reference) {
      auto ref = read_poses(path, r.reference);
      eval::ApeOptions ao;
      ao.alignment = eval::Alignment::kSE2;
      ao.association.max_diff = 0.02;
      auto e = ref.ok() ? eval::compute_ape(*ref, run->trajectory, ao)
                        : Expected<eval::ApeResult>(Error{ref.error()});
      ape = e.ok() ? fmt("%.3f", e->translation.rmse) + " | " + fmt("%.3f", e->translation.mean) +
                         " | " + fmt("%.3f", e->translation.max)
                   : "failed: " + e.error() + " | | ";
    }
    const std::string img = o.img + "/" + r.name + ".png";
    if (auto st = write_map_png(run->map, img, &run->trajectory); !st.ok()) log(st.error());
    md << "| " << r.name << " | " << r.note << " | " << run->frames << " | "
       << run->trajectory.size() << " | " << fmt("%.1f", run->wall) << " | "
       << fmt("%.1f", run->data_time) << " | " << ape << " | ![" << r.name << "](" << o.img_link
       << "/" << r.name << ".png) |\n";
  }
  md << "\n";
  return md.str();
}

std::string timing_section(const BenchOptions& o) {
  std::ostringstream md;
  md << "## (d) Speed\n\n";
  const std::string dir = o.work + "/speed_0.2";
  const std::string bag = dir + "/greenhouse.bag";
  if (!fs::exists(bag)) {  // part (b) was not run: the same recording as its 0.2 m/s scene
    log("simulating speed_0.2");
    const double duration = (o.quick ? 0.5 : 1.0) * 12.3 / 0.2;
    if (auto st = simulate_greenhouse(dir, {{"speed", 0.2}, {"duration", duration}}); !st.ok()) {
      return md.str() + "Simulation failed: " + st.error() + "\n\n";
    }
  }
  auto truth = read_tum(dir + "/ground_truth.tum");
  const double data_time = truth.ok() && truth->size() > 1
                               ? truth->poses.back().stamp - truth->poses.front().stamp
                               : 0.0;
  md << "`agrimap-cli run --pipeline ID --input greenhouse.bag --out DIR` as a child process "
        "pinned to CPU 0 (sched_setaffinity), the 0.2 m/s recording ("
     << fmt("%.1f", data_time)
     << " s of data): wall time from start to exit (bag reading, every step, the exports), "
        "peak resident memory from GNU time's %M (not the child's own ru_maxrss, which Linux "
        "starts at the forking benchmark's size). Real-time factor = data time / "
        "wall time; CPU time is user + system time of the child (getrusage), which is what one "
        "core spends when the machine is shared. Aim ≥ 10×.\n\n"
     << "| pipeline | wall [s] | real-time factor (wall) | CPU [s] | real-time factor (CPU) | "
        "peak RSS [MB] |\n|---|---:|---:|---:|---:|---:|\n";
  for (const char* id : {"afpcp", "cartographer2d"}) {
    log(std::string("timing agrimap-cli run --pipeline ") + id);
    auto r = run_child_on_one_core({o.cli, "run", "--pipeline", id, "--input", bag, "--out",
                                    o.work + "/cli_" + id, "--quiet"});
    if (!r.ok() || r->exit_code != 0) {
      md << "| " << id << " | failed (" << (r.ok() ? std::to_string(r->exit_code) : r.error())
         << ") | | |\n";
      continue;
    }
    md << "| " << id << " | " << fmt("%.2f", r->wall) << " | " << fmt("%.1f×", data_time / r->wall)
       << " | " << fmt("%.2f", r->cpu) << " | " << fmt("%.1f×", data_time / r->cpu) << " | "
       << fmt("%.0f", r->max_rss_mb) << " |\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace agrimap::afpcp::bench
