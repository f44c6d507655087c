#include "bench_scenes.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "bench_runs.h"
#include "eval/crop_row.h"
#include "eval/trajectory.h"
#include "pipelines.h"

namespace agrimap::afpcp::bench {
namespace {

namespace fs = std::filesystem;

// The paper's scene (Sec. 2.3.1): rows 3.985 m long, the middle row's centre line y = 0 from
// x = 0 (agrisim's greenhouse, three rows 1.2 m apart, 0.4 m canopy).
constexpr double kLeafLength = 3.985;  // [m] first to last leaf (agrisim `row_length`)
constexpr double kRowHalfWidth = 0.2;  // [m]
constexpr double kRowMargin = 0.1;     // [m] polygon margin around the canopy
// agrisim stands a 30 mm support rod (0 to 1.5 m high) on the centre line at each row end,
// centred on the first and last leaf's end (plugins/agrisim/greenhouse.cpp). The height band
// and the control group's horizontal ring both see it, and it is part of the row a map (and
// the paper's ruler on the costmap) shows, so the true extent of the mapped row is the leaves
// plus one rod radius at either end: x = -0.015 .. 4.000 m.
constexpr double kEndRodRadius = 0.015;                         // [m]
constexpr double kRowLength = kLeafLength + 2 * kEndRodRadius;  // [m] truth of the row length
// The finer ruler: the same runs' final map assembled at half the cell (`map_resolution`,
// which only the final map uses: the trajectories are checked to be the same).
constexpr double kFineResolution = 0.025;  // [m]
// [m] of the boustrophedon: the first aisle (outside row 1), the turn and the second aisle
// (between row 1 and the middle row), so the middle row is seen from beside and through row 1.
constexpr double kTwoPasses = 12.3;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void log(const std::string& s) { std::cerr << "afpcp_bench: " << s << std::endl; }

// Scene recording `name` with simulator `params` under the work folder (simulated once).
std::string scene(const BenchOptions& o, const std::string& name,
                  const pipeline::ParamValues& params) {
  const std::string dir = o.work + "/" + name;
  if (!fs::exists(dir + "/greenhouse.bag")) {
    log("simulating " + name);
    if (auto st = simulate_greenhouse(dir, params); !st.ok()) {
      throw std::runtime_error(st.error());
    }
  }
  return dir;
}

RunOutput run_or_throw(const std::shared_ptr<const pipeline::PipelineDef>& def,
                       const std::string& input, const pipeline::ParamValues& params = {}) {
  log("running " + def->id + " on " + input);
  auto r = run_pipeline(def, input, params);
  if (!r.ok()) throw std::runtime_error(r.error());
  return std::move(*r);
}

Trajectory truth_of(const std::string& dir) {
  auto t = read_tum(dir + "/ground_truth.tum");
  if (!t.ok()) throw std::runtime_error(t.error());
  return *t;
}

// The middle row's metrics on `map`, the row polygon moved into the map frame with the
// SE(2) alignment of the SLAM trajectory to the ground truth.
eval::CropRowMetrics middle_row(const RunOutput& run, const Trajectory& truth) {
  auto aligned = eval::associate_and_align(truth, run.trajectory, {}, eval::Alignment::kSE2);
  if (!aligned.ok()) throw std::runtime_error(aligned.error());
  const Eigen::Isometry3d T_map_world = aligned->alignment.T_ref_est.inverse();
  std::vector<Eigen::Vector2d> poly;
  const double x0 = -kRowMargin, x1 = kLeafLength + kRowMargin, h = kRowHalfWidth + kRowMargin;
  for (const auto& c : {Eigen::Vector2d(x0, -h), Eigen::Vector2d(x1, -h), Eigen::Vector2d(x1, h),
                        Eigen::Vector2d(x0, h)}) {
    poly.push_back((T_map_world * Eigen::Vector3d(c.x(), c.y(), 0.0)).head<2>());
  }
  eval::CropRowOptions opt;
  opt.axis = (T_map_world.linear() * Eigen::Vector3d::UnitX()).head<2>().normalized();
  auto m = eval::compute_crop_row_metrics(run.map, poly, opt);
  if (!m.ok()) throw std::runtime_error(m.error());
  return *m;
}

// Largest distance between corresponding poses of two runs on the same input [m]
// (infinite when their lengths differ).
double max_pose_difference(const Trajectory& a, const Trajectory& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(
        d, (a.poses[k].T_world_body.translation() - b.poses[k].T_world_body.translation()).norm());
  }
  return d;
}

eval::Statistics ape_of(const Trajectory& truth, const Trajectory& est) {
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kOrigin;  // the paper's per-timestamp error, common start
  auto r = eval::compute_ape(truth, est, o);
  if (!r.ok()) throw std::runtime_error(r.error());
  return r->translation;
}

eval::Statistics rpe_of(const Trajectory& truth, const Trajectory& est) {
  eval::RpeOptions o;
  o.delta = 1.0;
  o.delta_unit = eval::DeltaUnit::kMetres;
  o.pairs_from_reference = true;
  auto r = eval::compute_rpe(truth, est, o);
  if (!r.ok()) throw std::runtime_error(r.error());
  return r->translation;
}

std::string stats_cells(const eval::Statistics& s) {
  return fmt("%.4f", s.max) + " | " + fmt("%.4f", s.mean) + " | " + fmt("%.4f", s.median) + " | " +
         fmt("%.4f", s.rmse) + " | " + fmt("%.4f", s.std);
}

std::string png(const BenchOptions& o, const std::string& name, const RunOutput& run) {
  const std::string path = o.img + "/" + name + ".png";
  if (auto st = write_map_png(run.map, path, &run.trajectory); !st.ok()) log(st.error());
  return "![" + name + "](" + o.img_link + "/" + name + ".png)";
}

}  // namespace

std::string lad_section(const BenchOptions& o) {
  const double lads[] = {5.301, 4.830, 4.358, 3.887, 3.416, 2.945};
  // 0.4 m/s keeps the six scenes within the script's time budget on one core.
  const double speed = 0.4, duration = (o.quick ? 0.5 : 1.0) * kTwoPasses / speed;
  std::ostringstream md, fine;
  md << "## (a) Crop-row map metrics over six LADs\n\n"
     << "agrisim greenhouse, the first two aisles of the boustrophedon (" << kTwoPasses << " m at "
     << speed << " m/s), default odometry "
     << "and range noise, one run per LAD and method. Middle row, occupied = Nav2's 0.65 "
     << "threshold, row length = first to last occupied 5 cm bin along the row, edge to edge "
     << "(truth " << kRowLength << " m: the leaves' " << kLeafLength << " m plus the "
     << 1000 * kEndRodRadius << " mm of support rod that stands out at either end), gap = "
     << "longest run of empty bins between occupied ones (truth 0.08 m). Polygon: the canopy ±"
     << kRowMargin << " m, placed with the SE(2) alignment of the run's trajectory to the "
     << "ground truth.\n\n"
     << "| LAD [m²/m³] | pixels AF-PCP | pixels control | pixel gain | row length AF-PCP [m] | "
        "control [m] | row length err AF-PCP [m] | control [m] | max gap AF-PCP [m] | control "
        "[m] |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  fine << "Row length on a finer ruler: the final map of the same runs assembled at "
       << 100 * kFineResolution << " cm (`map_resolution`; the trajectories are those of the "
       << "runs above: DIFF), same polygon and threshold.\n\n"
       << "| LAD [m²/m³] | row length AF-PCP [m] | control [m] | err AF-PCP [m] | control [m] |\n"
       << "|---:|---:|---:|---:|---:|\n";
  double gain_sum = 0, err_a = 0, err_c = 0, gap_a = 0, gap_c = 0, fine_a = 0, fine_c = 0;
  double diff = 0.0;
  int n = 0;
  const pipeline::ParamValues fine_params = {{"map_resolution", kFineResolution}};
  for (const double lad : lads) {
    const std::string name = "lad_" + fmt("%.3f", lad);
    const std::string dir =
        scene(o, name, {{"lad", lad}, {"speed", speed}, {"duration", duration}});
    const std::string bag = dir + "/greenhouse.bag";
    const Trajectory truth = truth_of(dir);
    const RunOutput a = run_or_throw(make_afpcp_pipeline(), bag);
    const RunOutput c = run_or_throw(make_cartographer2d_pipeline(), bag);
    const auto ma = middle_row(a, truth), mc = middle_row(c, truth);
    const double gain = mc.occupied_cells > 0
                            ? 100.0 * (double(ma.occupied_cells) - double(mc.occupied_cells)) /
                                  double(mc.occupied_cells)
                            : 0.0;
    const double ea = std::abs(ma.row_length - kRowLength),
                 ec = std::abs(mc.row_length - kRowLength);
    md << "| " << fmt("%.3f", lad) << " | " << ma.occupied_cells << " | " << mc.occupied_cells
       << " | " << fmt("%+.1f%%", gain) << " | " << fmt("%.3f", ma.row_length) << " | "
       << fmt("%.3f", mc.row_length) << " | " << fmt("%.3f", ea) << " | " << fmt("%.3f", ec)
       << " | " << fmt("%.3f", ma.max_gap) << " | " << fmt("%.3f", mc.max_gap) << " |\n";
    gain_sum += gain, err_a += ea, err_c += ec, gap_a += ma.max_gap, gap_c += mc.max_gap, ++n;
    if (lad == lads[0] || lad == lads[5]) {
      png(o, name + "_afpcp", a);
      png(o, name + "_control", c);
    }
    const RunOutput a2 = run_or_throw(make_afpcp_pipeline(), bag, fine_params);
    const RunOutput c2 = run_or_throw(make_cartographer2d_pipeline(), bag, fine_params);
    diff = std::max({diff, max_pose_difference(a.trajectory, a2.trajectory),
                     max_pose_difference(c.trajectory, c2.trajectory)});
    const auto fa = middle_row(a2, truth), fc = middle_row(c2, truth);
    const double e2a = std::abs(fa.row_length - kRowLength),
                 e2c = std::abs(fc.row_length - kRowLength);
    fine << "| " << fmt("%.3f", lad) << " | " << fmt("%.3f", fa.row_length) << " | "
         << fmt("%.3f", fc.row_length) << " | " << fmt("%.3f", e2a) << " | " << fmt("%.3f", e2c)
         << " |\n";
    fine_a += e2a, fine_c += e2c;
  }
  md << "| **mean** | | | **" << fmt("%+.1f%%", gain_sum / n) << "** | | | **"
     << fmt("%.3f", err_a / n) << "** | **" << fmt("%.3f", err_c / n) << "** | **"
     << fmt("%.3f", gap_a / n) << "** | **" << fmt("%.3f", gap_c / n) << "** |\n"
     << "| paper | | | +155.7% | | | 0.019 | 0.086 | 0.124 | 0.456 |\n\n";
  std::string fine_md = fine.str();
  fine_md.replace(
      fine_md.find("DIFF"), 4,
      diff == 0.0 ? std::string("identical") : "at most " + fmt("%.1e", diff) + " m apart");
  md << fine_md << "| **mean** | | | **" << fmt("%.3f", fine_a / n) << "** | **"
     << fmt("%.3f", fine_c / n) << "** |\n\n";
  md << "Maps (free white, occupied black, unknown grey, trajectory red), LAD 5.301 and "
        "2.945:\n\n";
  for (const char* lad : {"5.301", "2.945"}) {
    for (const char* m : {"afpcp", "control"}) {
      md << "![lad " << lad << " " << m << "](" << o.img_link << "/lad_" << lad << "_" << m
         << ".png) ";
    }
  }
  md << "\n\n";
  return md.str();
}

std::string speed_section(const BenchOptions& o) {
  std::ostringstream md;
  md << "## (b) Localisation at 0.2 / 0.4 / 0.6 m/s\n\n"
     << "agrisim greenhouse, LAD 5.301, the first " << kTwoPasses
     << " m of the path (as in "
        "(a)), simulator default odometry (wheel radius "
        "errors +0.4 % / −0.2 %, 3 % slip noise). \"Per-timestamp error\" is what the paper "
        "calls RPE (Sec. 3.2: the absolute difference of true and estimated pose at each "
        "timestamp): translation error after aligning the first poses. RPE 1 m is evo's "
        "relative error over 1 m of path (formulas 7b–8). Metres.\n\n"
     << "| speed | method | max | mean | median | RMSE | std | RPE 1 m mean | RPE 1 m RMSE |\n"
     << "|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  const double paper_afpcp[] = {0.026, 0.029, 0.046}, paper_odom[] = {0.129, 0.138, 0.233};
  const double speeds[] = {0.2, 0.4, 0.6};
  std::ostringstream cmp;
  for (int k = 0; k < 3; ++k) {
    const double v = speeds[k];
    // 0.4 m/s at LAD 5.301 is part (a)'s first scene: the same recording.
    const double duration = (o.quick ? 0.5 : 1.0) * kTwoPasses / v;
    const std::string dir =
        k == 1 ? scene(o, "lad_5.301", {{"lad", 5.301}, {"speed", v}, {"duration", duration}})
               : scene(o, "speed_" + fmt("%.1f", v), {{"speed", v}, {"duration", duration}});
    const std::string bag = dir + "/greenhouse.bag";
    const Trajectory truth = truth_of(dir);
    const RunOutput a = run_or_throw(make_afpcp_pipeline(), bag);
    const RunOutput c = run_or_throw(make_cartographer2d_pipeline(), bag);
    auto odom = read_poses(bag, "/odom");
    if (!odom.ok()) throw std::runtime_error(odom.error());
    const auto sa = ape_of(truth, a.trajectory), sc = ape_of(truth, c.trajectory),
               so = ape_of(truth, *odom);
    const auto ra = rpe_of(truth, a.trajectory), rc = rpe_of(truth, c.trajectory),
               ro = rpe_of(truth, *odom);
    auto row = [&](const char* m, const eval::Statistics& s, const eval::Statistics& r) {
      md << "| " << fmt("%.1f", v) << " | " << m << " | " << stats_cells(s) << " | "
         << fmt("%.4f", r.mean) << " | " << fmt("%.4f", r.rmse) << " |\n";
    };
    row("AF-PCP", sa, ra);
    row("control group", sc, rc);
    row("odometry", so, ro);
    cmp << "| " << fmt("%.1f", v) << " | " << fmt("%.4f", sa.mean) << " | "
        << fmt("%.3f", paper_afpcp[k]) << " | " << fmt("%.4f", so.mean) << " | "
        << fmt("%.3f", paper_odom[k]) << " | " << fmt("%.1f%%", 100.0 * (1.0 - sa.mean / so.mean))
        << " | 79.9% (mean) |\n";
  }
  md << "\nAgainst the paper (Table 2), mean per-timestamp error [m]:\n\n"
     << "| speed | AF-PCP | paper AF-PCP | odometry | paper odometry | AF-PCP reduction | "
        "paper |\n|---:|---:|---:|---:|---:|---:|---:|\n"
     << cmp.str() << "\n";
  return md.str();
}

}  // namespace agrimap::afpcp::bench
