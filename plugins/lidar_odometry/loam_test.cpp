// LOAM: features land where the room has edges and planes, the registration recovers a known
// 6-DoF motion, and a cloud without rings gets a warning instead of features.
#include <gtest/gtest.h>

#include <iostream>

#include "eval/trajectory.h"
#include "loam_odometry.h"
#include "test_scene.h"

namespace agrimap::lidar_odometry {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// Distance of a room point from the nearest pole's axis, and from the nearest wall, floor or
// ceiling [m].
double pole_distance(const Eigen::Vector3d& p) {
  const double poles[6][2] = {{3, 2}, {-4, 3}, {6, -3}, {-2, -4}, {0, 4.5}, {-7, -1}};
  double best = 1e9;
  for (const auto& c : poles) best = std::min(best, std::hypot(p.x() - c[0], p.y() - c[1]));
  return best;
}
double plane_distance(const Eigen::Vector3d& p) {
  return std::min(
      {10.0 - std::abs(p.x()), 6.0 - std::abs(p.y()), std::abs(p.z()), std::abs(3.0 - p.z())});
}

// The synthetic room's floor is a surface to match, not ground rings moving with the sensor.
FeatureOptions room_options() {
  FeatureOptions o;
  o.remove_ground = false;
  return o;
}

TEST(LoamFeatures, EdgesLieOnPolesOrCornersAndPlanesOnSurfaces) {
  const Eigen::Isometry3d T = testing::pose_at(0.0);
  const LoamFeatures f = extract_features(testing::sweep(T, 0.0), room_options());
  ASSERT_TRUE(f.usable()) << f.warning;
  EXPECT_EQ(f.warning, "");
  EXPECT_GT(f.sharp->size(), 40u);
  EXPECT_GT(f.flat->size(), 100u);
  // A pole's surface, or where two surfaces meet (a corner or a wall's edge).
  auto on_structure = [&](const pcl::PointXYZ& p) {
    const Eigen::Vector3d q = T * p.getVector3fMap().cast<double>();
    const int walls = (10.0 - std::abs(q.x()) < 0.1) + (6.0 - std::abs(q.y()) < 0.1) +
                      (q.z() < 0.1) + (q.z() > 2.9);
    return (pole_distance(q) < 0.2 && q.z() > 0.01 && q.z() < 2.99) || walls >= 2;
  };
  std::size_t edges_on_structure = 0, flat_on_surface = 0, all_on_structure = 0;
  for (const auto& p : *f.sharp) edges_on_structure += on_structure(p);
  for (const auto& p : *f.flat) {
    if (plane_distance(T * p.getVector3fMap().cast<double>()) < 0.01) ++flat_on_surface;
  }
  const auto all = testing::xyz(testing::sweep(T, 0.0));
  for (const auto& p : *all) all_on_structure += on_structure(p);
  const double edge_share = double(edges_on_structure) / f.sharp->size(),
               base_share = double(all_on_structure) / all->size();
  std::cout << edges_on_structure << " / " << f.sharp->size() << " edges on poles or corners ("
            << base_share * 100 << " % of all points are), " << flat_on_surface << " / "
            << f.flat->size() << " planar points on surfaces\n";
  // Measured: 44 % of the edges against 11 % of all points; the rest lie where distant rings
  // graze a wall (LOAM's curvature is not normalised by range) and beside pole shadows.
  EXPECT_GT(edge_share, 3 * base_share);
  EXPECT_GT(edge_share, 0.35);
  EXPECT_EQ(flat_on_surface, f.flat->size());
}

TEST(LoamFeatures, ACloudWithoutRingsGetsAWarningAndNoFeatures) {
  PointCloudFrame f = testing::sweep(testing::pose_at(0.0), 0.0);
  f.fields = {"x", "y", "z", "intensity"};
  const LoamFeatures out = extract_features(f, room_options());
  EXPECT_FALSE(out.usable());
  EXPECT_EQ(out.warning,
            "the cloud has no 'ring' field: LOAM needs the scan lines for its curvature; no "
            "features");
}

TEST(LoamRegistration, RecoversAKnown6DofMotionScanToScan) {
  const Eigen::Isometry3d A = testing::pose_at(0.0), B = testing::pose_at(0.3);
  const Eigen::Isometry3d truth = A.inverse() * B;
  const LoamFeatures fa = extract_features(testing::sweep(A, 0.0), room_options());
  const LoamFeatures fb = extract_features(testing::sweep(B, 0.3), room_options());
  ScanToScanStatePtr s0, s1;
  ScanToScanOptions o;
  o.registration.rounds = 4;
  scan_to_scan(nullptr, fa, o, &s0);
  const OdometryUpdate up = scan_to_scan(s0, fb, o, &s1);
  ASSERT_TRUE(up.matched) << up.warning;
  const Eigen::Isometry3d d = truth.inverse() * up.T;
  std::cout << "scan-to-scan: " << d.translation().norm() << " m, "
            << eval::rotation_angle(d.rotation()) * kDeg << " deg, " << up.match.edge_matches
            << " edge / " << up.match.plane_matches << " plane matches\n";
  EXPECT_LT(d.translation().norm(), 0.03);  // measured 1.8 cm
  EXPECT_LT(eval::rotation_angle(d.rotation()) * kDeg, 0.2);
  EXPECT_GT(truth.translation().norm(), 0.15);  // the prior (identity) was far off
}

}  // namespace
}  // namespace agrimap::lidar_odometry
