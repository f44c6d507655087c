// End to end: about 10 m of agrisim's maize field at 48 days (20 s at 0.5 m/s, the 32-ring
// LiDAR at 1.2 m tilted -10 deg), written as a bag and read back through io, then both
// pipelines against the ground truth: APE (first poses aligned) and the end-point error.
// LIO_E2E_DURATION / LIO_E2E_DAYS override the run for the benchmark figures of the README.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "eval/trajectory.h"
#include "io/dataset.h"
#include "maize_scene.h"
#include "model/cloud.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"
#include "pipelines.h"

namespace agrimap::lidar_odometry {
namespace {

namespace fs = std::filesystem;
using pipeline::RunState;
using pipeline::Session;

double duration() {
  const char* v = std::getenv("LIO_E2E_DURATION");
  return v ? std::atof(v) : 20.0;  // [s]
}
std::string days() {
  const char* v = std::getenv("LIO_E2E_DAYS");
  return v ? v : "48";
}

fs::path simulate() {
  return simulate_maize("e2e", {{"duration", duration()}, {"growth_days", days()}});
}

struct Result {
  Trajectory trajectory;
  std::size_t map_points = 0;
  double seconds = 0.0;  // [s] wall time of the run
  std::size_t warnings = 0;
};

Result run(const std::shared_ptr<const pipeline::PipelineDef>& def,
           const pipeline::ParamValues& values = {}) {
  auto ds = io::open_dataset((simulate() / "maize.bag").string());
  EXPECT_TRUE(ds.ok());
  auto src = io::make_frame_source(*ds, *def);
  EXPECT_TRUE(src.ok()) << (src.ok() ? "" : src.error());
  Session s(def, *src);
  EXPECT_TRUE(s.set_params(values).empty());
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = s.run();
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(out.state, RunState::kDone) << out.error;
  if (const auto* t = s.products().at("trajectory").get<Trajectory>()) r.trajectory = *t;
  if (const auto* m = s.products().at("map").get<PointCloudFrame>())
    r.map_points = m->cloud->size();
  const auto warnings = s.context().warnings();
  r.warnings = warnings.size();
  for (std::size_t i = 0; i < std::min<std::size_t>(3, warnings.size()); ++i) {
    std::cout << def->id << " warning: " << warnings[i].message << "\n";
  }
  return r;
}

struct Errors {
  double ape_rmse = 0.0, ape_max = 0.0;  // [m]
  double end_point = 0.0;                // [m]
  double relative = 0.0;                 // end-point error / path length
};

Errors errors(const Trajectory& truth, const Trajectory& est) {
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kOrigin;
  auto a = eval::compute_ape(truth, est, o);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error());
  Errors e;
  if (!a.ok() || a->translation_errors.empty()) return e;
  e.ape_rmse = a->translation.rmse;
  e.ape_max = a->translation.max;
  e.end_point = a->translation_errors.back();
  e.relative = e.end_point / std::max(truth.path_length(), 1e-9);
  return e;
}

void report(const char* name, const Result& r, const Errors& e, double length) {
  std::cout << name << ": APE rmse " << e.ape_rmse << " m, max " << e.ape_max << " m, end point "
            << e.end_point << " m (" << 100.0 * e.relative << " % of " << length << " m), "
            << r.trajectory.size() / r.seconds << " frames/s, " << r.map_points << " map points, "
            << r.warnings << " warnings\n";
}

TEST(MaizeEndToEnd, GicpAndLoamFollowTheRowAt48Days) {
  auto truth = read_tum((simulate() / "ground_truth.tum").string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  const double length = truth->path_length();
  const Result own = run(make_gicp_pipeline());
  const Result pcl = run(make_gicp_pipeline(), {{"solver", std::string("pcl")}});
  const Result loam = run(make_loam_pipeline());
  ASSERT_GT(own.trajectory.size(), 150u);
  const Errors eo = errors(*truth, own.trajectory), ep = errors(*truth, pcl.trajectory),
               el = errors(*truth, loam.trajectory);
  report("gicp_odometry (own)", own, eo, length);
  report("gicp_odometry (pcl)", pcl, ep, length);
  report("loam", loam, el, length);
  std::cout << "time per frame own/pcl: " << own.seconds / pcl.seconds << "\n";
  if (duration() == 20.0 && days() == "48") {
    // Measured (2026-12-18, remove_ground on): own 0.69 m APE rmse, end point 1.31 m (13.1 %);
    // pcl 0.69 m, 1.32 m (13.2 %); loam 0.15 m, 0.23 m (2.25 %). Without the ground cut (the
    // ground rings pull the registration towards zero motion, docs/benchmarks/maize.md):
    // 23.4 / 24.7 / 49.5 %. A pipeline that did not move would be 10 m (100 %) off.
    EXPECT_GT(length, 9.0);
    EXPECT_LT(eo.ape_rmse, 1.0);
    EXPECT_LT(ep.ape_rmse, 1.0);
    EXPECT_LT(el.ape_rmse, 0.3);
    EXPECT_LT(eo.relative, 0.18);
    EXPECT_LT(ep.relative, 0.18);
    EXPECT_LT(el.relative, 0.04);
    EXPECT_LT(std::abs(eo.end_point - ep.end_point), 0.5);  // the two solvers agree
    EXPECT_EQ(own.warnings, 0u);
    EXPECT_GT(own.map_points, 1000u);
    EXPECT_GT(loam.map_points, 1000u);
  }
}

}  // namespace
}  // namespace agrimap::lidar_odometry
