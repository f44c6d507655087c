// Part (r) of the AF-PCP benchmark: the 2D robustness table. Each shared CARMEN log runs
// through cartographer2d_scan with the one shipped preset of its beam spacing (read from the
// log's first scan: 1 deg -> carmen-keyframes, 0.5 deg -> carmen-keyframes-0.5deg), no
// per-log settings, and gives one table row. bench/carmen_bench.sh runs the logs two at a time.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "bench_runs.h"
#include "bench_scenes.h"
#include "eval/trajectory.h"
#include "io/dataset.h"
#include "model/laser_scan.h"
#include "pipelines.h"
#include "shipped_presets.h"

namespace agrimap::afpcp::bench {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Beam count and spacing [rad] of the log's first LaserScan.
Expected<std::pair<std::size_t, double>> first_scan(const std::string& path) {
  auto ds = io::open_dataset(path);
  if (!ds.ok()) return Error{ds.error()};
  pipeline::Context ctx;
  for (const auto& st : (*ds)->streams()) {
    if (st.type != "LaserScan" || st.count == 0) continue;
    auto p = (*ds)->read(st.name, 0, ctx);
    if (!p.ok()) return Error{p.error()};
    if (const auto* s = p->get<LaserScan>()) return std::make_pair(s->size(), s->angle_increment);
  }
  return Error{path + ": no LaserScan stream"};
}

double metric(const RunOutput& r, const std::string& key) {
  auto it = r.metrics.find(key);
  return it == r.metrics.end() ? NAN : it->second;
}

}  // namespace

std::string carmen_header() {
  return "| log | beams | preset | scans | APE RMSE [m] | APE max [m] | wall [s] | data [s] | "
         "real-time factor | loop closures | doubtful nodes | doubtful stretches |\n"
         "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
}

std::string carmen_row(const BenchOptions& o, const std::string& log) {
  const std::string path = o.data + "/laser2d/carmen/" + log + "-corrected.log.gz";
  auto beams = first_scan(path);
  if (!beams.ok()) return "| " + log + " | " + beams.error() + " |\n";
  const bool half_degree = std::abs(beams->second) < 0.75 * M_PI / 180.0;
  const std::string preset_name = half_degree ? "carmen-keyframes-0.5deg" : "carmen-keyframes";
  auto params = shipped_scan_preset(AGRIMAP_PRESET_DIR, preset_name, o.overrides);
  if (!params.ok()) return "| " + log + " | " + params.error() + " |\n";
  std::cerr << "afpcp_bench: running " << log << " (" << preset_name << ")" << std::endl;
  auto run = run_pipeline(make_scan_pipeline(), path, *params);
  if (!run.ok()) return "| " + log + " | failed: " + run.error() + " |\n";
  std::string ape = "failed | ";
  auto ref = read_poses(path, "reference_pose");
  if (ref.ok()) {
    eval::ApeOptions ao;
    ao.alignment = eval::Alignment::kSE2;
    ao.association.max_diff = 0.02;
    auto e = eval::compute_ape(*ref, run->trajectory, ao);
    if (e.ok()) ape = fmt("%.3f", e->translation.rmse) + " | " + fmt("%.3f", e->translation.max);
  }
  std::ostringstream row;
  row << "| " << log << " | " << beams->first << " | " << preset_name << " | " << run->frames
      << " | " << ape << " | " << fmt("%.1f", run->wall) << " | " << fmt("%.1f", run->data_time)
      << " | " << fmt("%.1f×", run->data_time / run->wall) << " | "
      << fmt("%.0f", metric(*run, "global_slam.loop_closures")) << " | "
      << fmt("%.0f", metric(*run, "global_slam.doubtful_nodes")) << " | "
      << fmt("%.0f", metric(*run, "global_slam.doubtful_stretches")) << " |\n";
  if (!o.img.empty()) {
    if (auto st = write_map_png(run->map, o.img + "/carmen_" + log + ".png", &run->trajectory);
        !st.ok()) {
      std::cerr << "afpcp_bench: " << st.error() << "\n";
    }
  }
  return row.str();
}

}  // namespace agrimap::afpcp::bench
