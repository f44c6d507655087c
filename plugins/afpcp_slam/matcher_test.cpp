#include <gtest/gtest.h>

#include <cmath>

#include "ceres_matcher.h"
#include "correlative_matcher.h"
#include "fast_correlative_matcher.h"
#include "local_slam.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A submap of the room built from scans at the identity pose, and that scan's points.
struct Scene {
  ProbabilityGrid grid{0.05};
  std::vector<Eigen::Vector2d> points;
};
Scene make_scene() {
  Scene s;
  LocalSlamOptions o;
  const RangeData rd = range_data_from_scan(testing::scan_of_room({}, 0.0), o);
  for (int k = 0; k < 5; ++k) s.grid.insert(rd, Pose2{}, o.hit_probability, o.miss_probability);
  s.points = voxel_filter(rd.returns, 0.1);
  return s;
}

TEST(ScanMatchers, CorrelativeSearchRecoversATenCentimetreThreeDegreeOffset) {
  const Scene s = make_scene();
  const Pose2 initial{0.1, -0.08, 3 * kDeg};
  const MatchResult m = match_correlative(s.grid, s.points, initial, {0.15, 5 * kDeg, 0.1, 0.1});
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.pose.x, 0.0, 0.03);
  EXPECT_NEAR(m.pose.y, 0.0, 0.03);
  EXPECT_NEAR(m.pose.yaw, 0.0, 0.5 * kDeg);
}

TEST(ScanMatchers, CeresRecoversATenCentimetreThreeDegreeOffset) {
  const Scene s = make_scene();
  const Pose2 initial{0.1, 0.0, 3 * kDeg};
  CeresMatchOptions o;
  o.translation_weight = 0.0;  // no prior: the grid alone must pull the pose back
  o.rotation_weight = 0.0;
  o.max_iterations = 100;
  const MatchResult m = match_ceres(s.grid, s.points, initial, initial, o);
  EXPECT_NEAR(m.pose.x, 0.0, 0.01);
  EXPECT_NEAR(m.pose.y, 0.0, 0.01);
  EXPECT_NEAR(m.pose.yaw, 0.0, 0.3 * kDeg);
  EXPECT_GT(m.score, match_score(s.grid, s.points, initial));
}

TEST(ScanMatchers, CorrelativeThenCeresAsLocalSlamRunsThem) {
  const Scene s = make_scene();
  const Pose2 predicted{-0.07, 0.09, -2.5 * kDeg};
  const MatchResult c = match_correlative(s.grid, s.points, predicted, {0.1, 20 * kDeg, 0.1, 0.1});
  const MatchResult m = match_ceres(s.grid, s.points, c.pose, c.pose, {});
  EXPECT_NEAR(m.pose.x, 0.0, 0.015);
  EXPECT_NEAR(m.pose.y, 0.0, 0.015);
  EXPECT_NEAR(m.pose.yaw, 0.0, 0.3 * kDeg);
}

TEST(ScanMatchers, BranchAndBoundFindsALoopClosureOffsetExactly) {
  const Scene s = make_scene();
  const PrecomputedGrids grids(s.grid, 7);
  // The level-k value bounds every cell it covers.
  for (int k = 1; k < grids.depth(); ++k) {
    EXPECT_GE(grids.value(k, 40, 30), grids.value(k - 1, 40 + (1 << (k - 1)), 30));
  }
  const Pose2 initial{0.6, -0.45, 8 * kDeg};
  const MatchResult m = match_branch_and_bound(grids, s.points, initial, {1.0, 10 * kDeg, 0.5});
  ASSERT_TRUE(m.converged);
  EXPECT_NEAR(m.pose.x, 0.0, 0.05);
  EXPECT_NEAR(m.pose.y, 0.0, 0.05);
  EXPECT_NEAR(m.pose.yaw, 0.0, 0.6 * kDeg);
  // Exactness: no exhaustive candidate scores higher (level-0 score).
  const MatchResult brute =
      match_correlative(s.grid, s.points, initial, {1.0, 10 * kDeg, 0.0, 0.0});
  EXPECT_GE(m.score + 1e-9, match_score(s.grid, s.points, brute.pose) - 0.02);
  const MatchResult none = match_branch_and_bound(grids, s.points, initial, {1.0, 10 * kDeg, 0.99});
  EXPECT_FALSE(none.converged);
}

// Scan-only local SLAM with keyframes 0.6 m and 15 deg apart (the CARMEN logs' spacing): the
// default 0.1 m window cannot reach the second pose; the branch-and-bound window search can.
TEST(ScanMatchers, LocalSlamWithoutOdometryFindsAKeyframeSixtyCentimetresAway) {
  const Pose2 second{0.6, -0.3, 15 * kDeg};
  auto run = [&](bool branch_and_bound) {
    LocalSlamOptions o;
    o.correlative_branch_and_bound = branch_and_bound;
    if (branch_and_bound) o.correlative = {1.0, 25 * kDeg, 0.0, 0.0};
    return testing::second_keyframe(second, o);
  };
  const Pose2 found = run(true);
  EXPECT_NEAR(found.x, second.x, 0.02);
  EXPECT_NEAR(found.y, second.y, 0.02);
  EXPECT_NEAR(found.yaw, second.yaw, 0.5 * kDeg);
  EXPECT_GT(distance(run(false), second), 0.2) << "the default window really falls short";
}

}  // namespace
}  // namespace agrimap::afpcp
