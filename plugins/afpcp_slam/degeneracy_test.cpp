#include "degeneracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "local_slam.h"
#include "model/odometry.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

// The returns of a 180-beam scan (1 deg apart, facing +x) inside a corridor along `axis_yaw`
// with walls `half_width` [m] either side; beams that would travel beyond 30 m see nothing,
// as in a corridor whose ends are out of range.
std::vector<Eigen::Vector2d> corridor_scan(double axis_yaw, double half_width) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 180; ++i) {
    const double a = (-90.0 + i + 0.5) * M_PI / 180.0;
    const double across = std::sin(a - axis_yaw);  // beam component across the corridor
    if (std::abs(across) < 1e-9) continue;
    const double r = half_width / std::abs(across);
    if (r > 30.0) continue;
    out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

TEST(Degeneracy, CorridorIsWeakAlongItsAxisRoomIsNot) {
  const double axis = 20.0 * M_PI / 180.0;
  const Degeneracy corridor = scan_degeneracy(corridor_scan(axis, 1.0));
  EXPECT_GT(corridor.normals, 100);
  EXPECT_LT(corridor.weak_share, 1e-3);
  // The weak direction is the corridor's axis (up to sign).
  EXPECT_NEAR(
      std::abs(corridor.weak_direction.dot(Eigen::Vector2d(std::cos(axis), std::sin(axis)))), 1.0,
      1e-3);

  // The 6 m x 4 m room of the matcher tests seen from inside: walls in both directions.
  LocalSlamOptions o;
  const auto room = range_data_from_scan(testing::scan_of_room({0.3, -0.2, 0.1}, 0.0), o);
  const Degeneracy d = scan_degeneracy(room.returns);
  EXPECT_GT(d.normals, 100);
  EXPECT_GT(d.weak_share, 0.2);
}

TEST(Degeneracy, FewStraightPiecesGiveNoEvidence) {
  // Scattered points (no neighbour within the radius) make no normals: share stays 0.5.
  std::vector<Eigen::Vector2d> sparse;
  for (int i = 0; i < 50; ++i) sparse.emplace_back(i * 1.0, (i % 2) * 1.0);
  const Degeneracy d = scan_degeneracy(sparse);
  EXPECT_EQ(d.normals, 0);
  EXPECT_DOUBLE_EQ(d.weak_share, 0.5);
}

TEST(Degeneracy, WarnsWhenFivePercentOfTheScansAreCorridor) {
  std::vector<double> shares(100, 0.3);
  EXPECT_EQ(degeneracy_warning(shares), "");
  for (int i = 0; i < 4; ++i) shares[static_cast<std::size_t>(i)] = 0.001;
  shares[4] = 0.02;
  EXPECT_EQ(degeneracy_warning(shares), "");  // 4 %: 0.02 itself is not degenerate
  shares[4] = 0.0199;
  EXPECT_EQ(degeneracy_warning(shares).rfind("5 of 100 scans barely constrain one direction", 0),
            0u);
  EXPECT_EQ(degeneracy_warning({}), "");
}

TEST(Degeneracy, LocalSlamInACorridorHasOnlyThePredictionAlongIt) {
  // A 2 m wide corridor whose ends lie beyond the 8 m range: every scan is the same, so only
  // the prediction knows how far the robot went. With exact odometry local SLAM keeps it; scan
  // only (constant velocity from a standing start) it never moves: the limit the warning
  // names, and why the Intel log's corridors stay short without odometry.
  const testing::Segments corridor = {{{-40, -1}, {60, -1}}, {{-40, 1}, {60, 1}}};
  std::vector<Odometry> odom;
  std::vector<LaserScan> scans;
  for (int k = 0; k < 40; ++k) {
    Odometry m;
    m.stamp = k * 0.5;
    m.position = {0.3 * k, 0.0, 0.0};
    odom.push_back(m);
    scans.push_back(testing::scan_of(corridor, {0.3 * k, 0.0, 0.0}, m.stamp, 360));
  }
  auto final_x = [&](const OdometryTrack& track, bool use_odometry) {
    LocalSlamOptions o;
    o.range_max = 8.0;
    o.use_odometry = use_odometry;
    std::shared_ptr<const LocalSlamState> st;
    LocalSlamUpdate up;
    for (const auto& scan : scans) {
      up = add_scan(st, scan, track, o);
      st = up.state;
      EXPECT_LT(scan_degeneracy(range_data_from_scan(scan, o).returns).weak_share, 0.01);
    }
    return up.pose.x;
  };
  EXPECT_NEAR(final_x(OdometryTrack(odom), true), 0.3 * 39, 0.01);
  EXPECT_NEAR(final_x(OdometryTrack(), false), 0.0, 0.01);
}

}  // namespace
}  // namespace agrimap::afpcp
