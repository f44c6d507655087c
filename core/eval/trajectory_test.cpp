#include "eval/trajectory.h"

#include <gtest/gtest.h>

#include "eval/test_helpers.h"

namespace agrimap::eval {
namespace {

using testing::deg;
using testing::line;
using testing::make_pose;

bool has(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Ape, ConstantOffsetHandComputed) {
  const Trajectory ref = line(5);
  Trajectory est = ref;
  for (Pose3& p : est.poses) p.T_world_body.translation() += Eigen::Vector3d(0.3, 0.4, 0.0);
  const auto r = compute_ape(ref, est);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->associated, 5u);
  EXPECT_NEAR(r->translation.rmse, 0.5, 1e-12);
  EXPECT_NEAR(r->translation.max, 0.5, 1e-12);
  EXPECT_NEAR(r->translation.std, 0.0, 1e-12);
  EXPECT_NEAR(r->rotation.max, 0.0, 1e-9);
  // SE(3) alignment removes the offset.
  ApeOptions o;
  o.alignment = Alignment::kSE3;
  const auto aligned = compute_ape(ref, est, o);
  ASSERT_TRUE(aligned.ok()) << aligned.error();
  EXPECT_NEAR(aligned->translation.max, 0.0, 1e-9);
}

TEST(Ape, RotationErrorAcrossPlusMinusPi) {
  Trajectory ref, est;
  ref.poses.push_back(make_pose(0, 0, 0, 0, deg(179)));
  est.poses.push_back(make_pose(0, 0, 0, 0, deg(-179)));
  const auto r = compute_ape(ref, est);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->rotation.max, 2.0, 1e-9);  // 2 deg, not 358 deg
  EXPECT_TRUE(has(r->warnings, "only 1 pose associated"));
}

TEST(Ape, ErrorsForEmptyAndDisjointTrajectories) {
  EXPECT_FALSE(compute_ape(Trajectory{}, line(3)).ok());
  EXPECT_FALSE(compute_ape(line(3), Trajectory{}).ok());
  Trajectory late = line(3);
  for (Pose3& p : late.poses) p.stamp += 100.0;
  const auto none = compute_ape(line(3), late);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("no matching stamps"), std::string::npos);
  ApeOptions se3;
  se3.alignment = Alignment::kSE3;
  EXPECT_NE(compute_ape(line(2), line(2), se3).error().find("at least 3"), std::string::npos);
}

TEST(Rpe, ScaleDriftPerFrame) {
  const Trajectory ref = line(6);       // x = 0 1 2 3 4 5
  const Trajectory est = line(6, 1.1);  // 10 % too long per step
  const auto r = compute_rpe(ref, est);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->pairs.size(), 5u);
  EXPECT_NEAR(r->translation.mean, 0.1, 1e-12);
  EXPECT_NEAR(r->translation.rmse, 0.1, 1e-12);  // afpcp formula 8
  RpeOptions o;
  o.delta = 2;  // consecutive pairs (0,2) (2,4)
  const auto two = compute_rpe(ref, est, o);
  ASSERT_TRUE(two.ok()) << two.error();
  EXPECT_EQ(two->pairs, (std::vector<IndexPair>{{0, 2}, {2, 4}}));
  EXPECT_NEAR(two->translation.max, 0.2, 1e-12);
  o.all_pairs = true;  // (0,2) (1,3) (2,4) (3,5)
  EXPECT_EQ(compute_rpe(ref, est, o)->pairs.size(), 4u);
}

TEST(Rpe, RotationDriftAcrossPi) {
  Trajectory ref, est;
  for (int k = 0; k < 4; ++k) {
    ref.poses.push_back(make_pose(k, k, 0, 0, deg(178 + k)));      // 178 179 180 181 deg
    est.poses.push_back(make_pose(k, k, 0, 0, deg(178 + 2 * k)));  // one extra degree a step
  }
  const auto r = compute_rpe(ref, est);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->rotation.min, 1.0, 1e-9);
  EXPECT_NEAR(r->rotation.max, 1.0, 1e-9);
}

TEST(Rpe, MetresFollowEvoConsecutivePairs) {
  const Trajectory ref = line(11, 0.5);  // x = 0 0.5 ... 5
  RpeOptions o;
  o.delta = 1.0;
  o.delta_unit = DeltaUnit::kMetres;
  const auto r = compute_rpe(ref, ref, o);
  ASSERT_TRUE(r.ok()) << r.error();
  // evo keeps the first pose 1 m along (index 2), not pose 0.
  EXPECT_EQ(r->pairs, (std::vector<IndexPair>{{2, 4}, {4, 6}, {6, 8}, {8, 10}}));
  EXPECT_NEAR(r->translation.max, 0.0, 1e-12);
  o.all_pairs = true;
  const auto all = compute_rpe(ref, ref, o);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->pairs.size(), 9u);  // (i, i + 2) for i = 0 .. 8
  EXPECT_EQ(all->pairs.front(), IndexPair(0, 2));
}

TEST(Rpe, BadDeltaAndNoPairAreErrors) {
  RpeOptions o;
  o.delta = 0;
  EXPECT_FALSE(compute_rpe(line(3), line(3), o).ok());
  o.delta = 1.5;
  EXPECT_FALSE(compute_rpe(line(3), line(3), o).ok());
  o.delta = 5;
  EXPECT_NE(compute_rpe(line(3), line(3), o).error().find("no pose pair"), std::string::npos);
  o.delta = 100.0;
  o.delta_unit = DeltaUnit::kMetres;
  EXPECT_NE(compute_rpe(line(3), line(3), o).error().find("path length 2 m"), std::string::npos);
}

TEST(Rpe, Sim3AlignmentRemovesScale) {
  const Trajectory ref = testing::wiggly(20);
  Trajectory est = ref;
  for (Pose3& p : est.poses) p.T_world_body.translation() *= 0.5;
  EXPECT_GT(compute_rpe(ref, est)->translation.max, 0.1);
  RpeOptions o;
  o.alignment = Alignment::kSim3;
  const auto r = compute_rpe(ref, est, o);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->alignment.scale, 2.0, 1e-9);
  EXPECT_NEAR(r->translation.max, 0.0, 1e-9);
}

TEST(RpeAverage, Formula9HandComputed) {
  // Every pair dt apart is 0.1 dt m too long: RMSE(dt) = 0.1 dt, mean over dt = 1..3 is 0.2.
  const auto r = compute_rpe_average(line(4), line(4, 1.1));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->rmse_per_delta.size(), 3u);
  EXPECT_NEAR(r->rmse_per_delta[2], 0.3, 1e-12);
  EXPECT_NEAR(r->rmse, 0.2, 1e-12);
  EXPECT_FALSE(compute_rpe_average(line(1), line(1)).ok());
}

TEST(Units, ParseDeltaUnit) {
  EXPECT_EQ(parse_delta_unit("m").value(), DeltaUnit::kMetres);
  EXPECT_EQ(parse_delta_unit("frames").value(), DeltaUnit::kFrames);
  EXPECT_FALSE(parse_delta_unit("s").ok());
}

}  // namespace
}  // namespace agrimap::eval
