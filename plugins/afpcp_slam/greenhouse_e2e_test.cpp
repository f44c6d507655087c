// End to end: a short agrisim greenhouse run, written as a bag and read back through io, then
// AF-PCP and the control group against the ground truth and the wheel odometry (RPE, afpcp
// paper Sec. 2.3.2, formulas 7b-8).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "eval/trajectory.h"
#include "greenhouse_pipeline.h"
#include "io/dataset.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"
#include "pipelines.h"

namespace agrimap::afpcp {
namespace {

namespace fs = std::filesystem;
using pipeline::RunState;
using pipeline::Session;

// The run: 15 s at 0.2 m/s with a poorly calibrated robot (wheel radius errors +-1 %, 5 % slip
// noise) so that the odometry visibly drifts on a short straight run. AFPCP_E2E_DURATION,
// AFPCP_E2E_SPEED and AFPCP_E2E_ODOM=default (the simulator's calibrated odometry) override it
// for benchmarks; AFPCP_E2E_OUT=DIR also writes the three trajectories there as TUM.
double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}
const double kDuration = env_or("AFPCP_E2E_DURATION", 15.0);  // [s]
const double kSpeed = env_or("AFPCP_E2E_SPEED", 0.2);         // [m/s]
bool default_odometry() {
  const char* v = std::getenv("AFPCP_E2E_ODOM");
  return v && std::string(v) == "default";
}

fs::path simulate() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() /
        ("afpcp_e2e_" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(d);
    Session s(agrisim::make_greenhouse_pipeline(),
              std::make_shared<pipeline::MemoryFrameSource>(
                  std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
    pipeline::ParamValues v{{"duration", kDuration}, {"speed", kSpeed}};
    if (!default_odometry()) {
      v["odom_left_error"] = 0.01;
      v["odom_right_error"] = -0.01;
      v["odom_slip"] = 0.05;
    }
    EXPECT_TRUE(s.set_params(v).empty());
    EXPECT_EQ(s.run().state, RunState::kDone);
    const auto* rec = s.products().at("recording").get<pipeline::ExportablePtr>();
    auto files = (*rec)->write(d.string(), s.context());
    EXPECT_TRUE(files.ok());
    return d;
  }();
  return dir;
}

struct RunResult {
  Trajectory trajectory;
  double seconds = 0.0;  // [s] wall time
};

RunResult run_pipeline(const std::shared_ptr<const pipeline::PipelineDef>& def) {
  auto ds = io::open_dataset((simulate() / "greenhouse.bag").string());
  EXPECT_TRUE(ds.ok());
  auto src = io::make_frame_source(*ds, *def);
  EXPECT_TRUE(src.ok()) << (src.ok() ? "" : src.error());
  Session s(def, *src);
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = s.run();
  RunResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(out.state, RunState::kDone) << out.error;
  if (const auto* t = s.products().at("trajectory").get<Trajectory>()) r.trajectory = *t;
  for (const auto& w : s.context().warnings()) {
    EXPECT_EQ(w.message.find("does not cover"), std::string::npos) << w.message;
  }
  return r;
}

Trajectory odometry_trajectory() {
  auto ds = io::open_dataset((simulate() / "greenhouse.bag").string());
  Trajectory t;
  pipeline::Context ctx;
  for (const auto& st : (*ds)->streams()) {
    if (st.name != "/odom") continue;
    for (std::size_t i = 0; i < st.count; ++i) {
      auto p = (*ds)->read(st.name, i, ctx);
      if (!p.ok()) continue;
      const auto* o = p->get<Odometry>();
      if (o) t.poses.push_back(Pose3::from(o->stamp, o->position, o->orientation));
    }
  }
  return t;
}

eval::Statistics ape(const Trajectory& truth, const Trajectory& est) {
  eval::ApeOptions o;
  o.alignment = eval::Alignment::kOrigin;
  auto r = eval::compute_ape(truth, est, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error());
  return r.ok() ? r->translation : eval::Statistics{};
}

eval::Statistics rpe(const Trajectory& truth, const Trajectory& est, double delta_m) {
  eval::RpeOptions o;
  o.delta = delta_m;
  o.delta_unit = eval::DeltaUnit::kMetres;
  o.pairs_from_reference = true;
  auto r = eval::compute_rpe(truth, est, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error());
  return r.ok() ? r->translation : eval::Statistics{};
}

TEST(GreenhouseEndToEnd, AfpcpBeatsTheOdometryAndReportsTheControlGroup) {
  auto truth = read_tum((simulate() / "ground_truth.tum").string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  const RunResult afpcp = run_pipeline(make_afpcp_pipeline());
  const RunResult control = run_pipeline(make_cartographer2d_pipeline());
  const Trajectory odom = odometry_trajectory();
  ASSERT_GT(afpcp.trajectory.size(), 100u);
  if (const char* out = std::getenv("AFPCP_E2E_OUT")) {
    EXPECT_TRUE(write_tum(afpcp.trajectory, std::string(out) + "/afpcp.tum").ok());
    EXPECT_TRUE(write_tum(control.trajectory, std::string(out) + "/cartographer2d.tum").ok());
    EXPECT_TRUE(write_tum(odom, std::string(out) + "/odometry.tum").ok());
    EXPECT_TRUE(write_tum(*truth, std::string(out) + "/ground_truth.tum").ok());
  }
  // The paper's per-timestamp error against ground truth (Sec. 3.2: "for each timestamp, the
  // absolute difference between the true pose and the estimated pose"), both trajectories
  // aligned at their first pose; and evo's RPE over 1 m of path (formulas 7b-8).
  const auto a = ape(*truth, afpcp.trajectory), c = ape(*truth, control.trajectory),
             o = ape(*truth, odom);
  std::cout << "APE (origin) [m] mean/max/rmse: afpcp " << a.mean << " / " << a.max << " / "
            << a.rmse << "; control " << c.mean << " / " << c.max << " / " << c.rmse
            << "; odometry " << o.mean << " / " << o.max << " / " << o.rmse << "\n";
  const auto ra = rpe(*truth, afpcp.trajectory, 1.0), rc = rpe(*truth, control.trajectory, 1.0),
             ro = rpe(*truth, odom, 1.0);
  std::cout << "RPE 1 m [m] mean/max/rmse: afpcp " << ra.mean << " / " << ra.max << " / " << ra.rmse
            << "; control " << rc.mean << " / " << rc.max << " / " << rc.rmse << "; odometry "
            << ro.mean << " / " << ro.max << " / " << ro.rmse << "\n";
  EXPECT_LT(a.mean, o.mean);
  EXPECT_LT(a.max, o.max);
  EXPECT_LT(a.mean, 0.03);
  if (!default_odometry()) {
    EXPECT_LT(ra.mean, ro.mean);
  }
  std::cout << "real-time factor: afpcp " << kDuration / afpcp.seconds << "x, control "
            << kDuration / control.seconds << "x\n";
}

}  // namespace
}  // namespace agrimap::afpcp
