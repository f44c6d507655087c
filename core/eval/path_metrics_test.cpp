#include "eval/path_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 40 x 20 m mask at 0.1 m from (-10, -10): non-drivable where x >= x_obstacle.
BinaryMask half_plane(double x_obstacle) {
  BinaryMask m;
  m.geometry.width = 400;
  m.geometry.height = 200;
  m.geometry.resolution = 0.1;
  m.geometry.origin = {-10.0, -10.0, 0.0};
  m.values.resize(m.geometry.cell_count());
  for (int cy = 0; cy < m.geometry.height; ++cy) {
    for (int cx = 0; cx < m.geometry.width; ++cx) {
      m.values[m.geometry.index(cx, cy)] = m.geometry.cell_centre(cx, cy).x() >= x_obstacle;
    }
  }
  return m;
}

TEST(Raoc, StraightPathHalfInCrops) {
  // Capsule of a 10 m segment and a 2 m tool: 10 * 2 + pi * 1^2 m^2; crops cover x >= 5,
  // exactly half by symmetry (formula 5).
  const auto r = compute_raoc({{{0, 0}, {10, 0}}}, 2.0, half_plane(5.0));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->covered_area, 20.0 + kPi, 0.005 * (20.0 + kPi));
  EXPECT_NEAR(r->raoc, 0.5, 0.003);
  EXPECT_DOUBLE_EQ(r->resolution, 0.02);
  EXPECT_EQ(r->outside_area, 0.0);
}

TEST(Raoc, ZeroAndFullCollision) {
  EXPECT_DOUBLE_EQ(compute_raoc({{{0, 0}, {5, 0}}}, 1.5, half_plane(100.0))->raoc, 0.0);
  EXPECT_DOUBLE_EQ(compute_raoc({{{0, 0}, {5, 0}}}, 1.5, half_plane(-100.0))->raoc, 1.0);
}

TEST(Raoc, PointDiagonalAndUnionOfPaths) {
  const BinaryMask free = half_plane(100.0);
  const auto disc = compute_raoc({{{1, 1}}}, 2.0, free);
  ASSERT_TRUE(disc.ok()) << disc.error();
  EXPECT_NEAR(disc->covered_area, kPi, 0.01 * kPi);
  const Polyline diagonal = {{0, 0}, {3, 4}};  // 5 m long
  const auto diag = compute_raoc({diagonal}, 1.0, free);
  ASSERT_TRUE(diag.ok());
  EXPECT_NEAR(diag->covered_area, 5.0 + kPi / 4, 0.01 * (5.0 + kPi / 4));
  const auto twice = compute_raoc({diagonal, diagonal}, 1.0, free);  // overlap counted once
  EXPECT_DOUBLE_EQ(twice->covered_area, diag->covered_area);
}

TEST(Raoc, AreaOutsideTheLabelsIsReported) {
  const Polyline beyond = {{25, 0}, {35, 0}};  // x 25..35: the mask ends at x = 30
  const auto r = compute_raoc({beyond}, 2.0, half_plane(100.0));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_GT(r->outside_area, 10.0);
  EXPECT_FALSE(r->warnings.empty());
  EXPECT_DOUBLE_EQ(r->raoc, 0.0);
  RaocOptions o;
  o.outside_is_non_drivable = true;
  EXPECT_NEAR(compute_raoc({beyond}, 2.0, half_plane(100.0), o)->raoc, 0.5, 0.01);
}

TEST(Raoc, Errors) {
  EXPECT_FALSE(compute_raoc({}, 1.0, half_plane(0)).ok());
  EXPECT_FALSE(compute_raoc({{{0, 0}, {1, 0}}}, 0.0, half_plane(0)).ok());
  EXPECT_FALSE(compute_raoc({{{0, 0}, {NAN, 0}}}, 1.0, half_plane(0)).ok());
  EXPECT_FALSE(compute_raoc({{{500, 500}}}, 1.0, half_plane(0)).ok());  // all outside
  RaocOptions tiny;
  tiny.resolution = 1e-6;
  EXPECT_NE(compute_raoc({{{0, 0}, {1e3, 1e3}}}, 1.0, half_plane(0), tiny).error().find("coarser"),
            std::string::npos);
}

TEST(LaneDeviation, HandComputedMaeAndRmse) {
  const std::vector<Polyline> reference = {{{-1, 0}, {11, 0}}};
  // 11 samples at 0.1 m off the lane and 11 at 0.3 m: MAE 0.2, RMSE sqrt((.01 + .09) / 2).
  const auto r = compute_lane_deviation({{{0, 0.1}, {1, 0.1}}, {{0, -0.3}, {1, -0.3}}}, reference);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->distances.count, 22u);
  EXPECT_NEAR(r->mae, 0.2, 1e-12);
  EXPECT_NEAR(r->rmse, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(r->distances.std, 0.1, 1e-12);
}

TEST(LaneDeviation, NearestOfSeveralLanesAndMaxDistance) {
  const std::vector<Polyline> lanes = {{{0, 0}, {10, 0}}, {{0, 3}, {10, 3}}};
  LaneDeviationOptions o;
  o.sample_spacing = 0.5;
  o.max_distance = 1.0;
  // Along y = 2.8 (0.2 from lane 2), then a headland jump to y = 1.5 (1.5 from both).
  const auto r = compute_lane_deviation({{{0, 2.8}, {2, 2.8}}, {{5, 1.5}}}, lanes, o);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->distances.count, 5u);
  EXPECT_EQ(r->beyond_max, 1u);
  EXPECT_NEAR(r->mae, 0.2, 1e-12);
  EXPECT_FALSE(compute_lane_deviation({{{5, 1.5}}}, lanes, o).ok());
  EXPECT_FALSE(compute_lane_deviation({}, lanes).ok());
  EXPECT_FALSE(compute_lane_deviation({{{0, 0}}}, {}).ok());
}

TEST(Polylines, DistanceAndSampling) {
  const Polyline l = {{0, 0}, {1, 0}, {1, 1}};
  EXPECT_NEAR(distance_to_polyline({2, 2}, l), std::sqrt(2.0), 1e-12);  // beyond the end
  EXPECT_NEAR(distance_to_polyline({0.5, 0.2}, l), 0.2, 1e-12);
  EXPECT_NEAR(distance_to_polyline({3, 4}, {{0, 0}}), 5.0, 1e-12);
  const auto s = sample_polyline(l, 0.25);
  ASSERT_EQ(s.size(), 9u);
  EXPECT_TRUE(s[4].isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(s[8].isApprox(Eigen::Vector2d(1, 1)));
}

}  // namespace
}  // namespace agrimap::eval
