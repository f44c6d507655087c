// GICP, both solvers: a known 6-DoF motion between two synthetic sweeps, and the real
// gicp_pair (two Velodyne HDL-32 scans) against its relative.txt, with the solvers' times.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include "eval/trajectory.h"
#include "gicp.h"
#include "io/cloud/cloud_io.h"
#include "test_files.h"
#include "test_scene.h"

namespace agrimap::lidar_odometry {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Errors {
  double translation = 0.0;  // [m]
  double rotation = 0.0;     // [deg]
};
Errors errors(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& est) {
  const Eigen::Isometry3d d = truth.inverse() * est;
  return {d.translation().norm(), eval::rotation_angle(d.rotation()) * kDeg};
}

GicpResult align(GicpSolver solver, const XyzCloud::Ptr& source, const XyzCloud::Ptr& target,
                 const Eigen::Isometry3d& guess, GicpOptions o = {}) {
  o.solver = solver;
  if (solver == GicpSolver::kPcl) return align_pcl(source, target, guess, o);
  const auto s = prepare_cloud(source, o.covariance_neighbours);
  const auto t = prepare_cloud(target, o.covariance_neighbours);
  return align_own(*s, *t, guess, o);
}

class BothSolvers : public ::testing::TestWithParam<GicpSolver> {};

TEST_P(BothSolvers, RecoverAKnown6DofMotionBetweenTwoSweeps) {
  const Eigen::Isometry3d A = testing::pose_at(0.0), B = testing::pose_at(0.6);
  const Eigen::Isometry3d truth = A.inverse() * B;  // T_A_B: 0.3 m, 3.4 deg yaw, roll, pitch
  auto src =
      std::make_shared<XyzCloud>(voxel_downsample(*testing::xyz(testing::sweep(B, 0.0)), 0.2));
  auto tgt =
      std::make_shared<XyzCloud>(voxel_downsample(*testing::xyz(testing::sweep(A, 0.0)), 0.2));
  const GicpResult r = align(GetParam(), src, tgt, Eigen::Isometry3d::Identity());
  const Errors e = errors(truth, r.T_target_source);
  std::cout << "synthetic: " << e.translation << " m, " << e.rotation << " deg, " << r.iterations
            << " iterations\n";
  EXPECT_LT(e.translation, 0.02);
  EXPECT_LT(e.rotation, 0.2);
  // The identity (the start) is 0.3 m and 3.4 deg off: the solver really moved.
  EXPECT_GT(errors(truth, Eigen::Isometry3d::Identity()).translation, 0.25);
}

INSTANTIATE_TEST_SUITE_P(Solvers, BothSolvers,
                         ::testing::Values(GicpSolver::kPcl, GicpSolver::kOwn),
                         [](const auto& info) {
                           return std::string(info.param == GicpSolver::kPcl ? "pcl" : "own");
                         });

XyzCloud::Ptr read_pair_cloud(const std::string& name, double voxel) {
  auto f = io::read_cloud_file(test::shared_data("cloud3d/gicp_pair/" + name));
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error());
  if (!f.ok()) return std::make_shared<XyzCloud>();
  // The ~5000 self-hits within 1 m of the sensor (the car) move with it: range_min 1 m.
  return std::make_shared<XyzCloud>(
      voxel_downsample(finite_in_range(*f->cloud, 1.0, 100.0), voxel));
}

// Bounds per voxel size [m]: translation [m], rotation [deg]. Both solvers measured 0.8 / 0.5
// cm and 0.06 / 0.04 deg at full resolution, 1.7 cm and 0.24 / 0.25 deg at 0.1 m (the
// default): the voxel centroids of the sparse rings cost a little yaw.
struct PairCase {
  double voxel, max_translation, max_rotation;
};

class GicpPair : public ::testing::TestWithParam<PairCase> {};

// relative.txt is T_target_source for target 251370668, source 251371071 (fast_gicp's test).
TEST_P(GicpPair, BothSolversRecoverTheReference) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const PairCase c = GetParam();
  Eigen::Isometry3d ref = Eigen::Isometry3d::Identity();
  std::ifstream in(test::shared_data("cloud3d/gicp_pair/relative.txt"));
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) in >> ref.matrix()(i, j);
  }
  ASSERT_TRUE(in) << "relative.txt";
  const auto target = read_pair_cloud("251370668.pcd", c.voxel);
  const auto source = read_pair_cloud("251371071.pcd", c.voxel);
  ASSERT_GT(source->size(), 10000u);
  double seconds[2] = {0.0, 0.0};
  for (const GicpSolver s : {GicpSolver::kPcl, GicpSolver::kOwn}) {
    const auto t0 = std::chrono::steady_clock::now();
    const GicpResult r = align(s, source, target, Eigen::Isometry3d::Identity());
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seconds[static_cast<int>(s)] = dt;
    const Errors e = errors(ref, r.T_target_source);
    std::cout << "voxel " << c.voxel << " m, " << (s == GicpSolver::kPcl ? "pcl" : "own") << ": "
              << e.translation << " m, " << e.rotation << " deg, " << r.iterations
              << " iterations, " << dt * 1e3 << " ms (" << source->size() << " / " << target->size()
              << " points)\n";
    EXPECT_LT(e.translation, c.max_translation);
    EXPECT_LT(e.rotation, c.max_rotation);
  }
  std::cout << "time own/pcl (both clouds' covariances computed): " << seconds[1] / seconds[0]
            << "\n";
}

INSTANTIATE_TEST_SUITE_P(VoxelSizes, GicpPair,
                         ::testing::Values(PairCase{0.0, 0.015, 0.1}, PairCase{0.1, 0.03, 0.35}),
                         [](const auto& info) {
                           return info.param.voxel > 0.0 ? std::string("voxel_10cm")
                                                         : std::string("full_resolution");
                         });

}  // namespace
}  // namespace agrimap::lidar_odometry
