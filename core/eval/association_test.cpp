#include "eval/association.h"

#include <gtest/gtest.h>

#include "eval/test_helpers.h"

namespace agrimap::eval {
namespace {

using testing::make_pose;

Trajectory stamps(const std::vector<double>& t) {
  Trajectory traj;
  for (double s : t) traj.poses.push_back(make_pose(s, s, 0.0));
  return traj;
}

bool has_warning(const Association& a, const std::string& text) {
  for (const auto& w : a.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Association, MatchesNearestWithinMaxDiff) {
  const auto a = associate(stamps({0.0, 1.0, 2.0, 3.0}), stamps({0.005, 1.02, 1.995, 5.0}));
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->ref_indices, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(a->est_indices, (std::vector<std::size_t>{0, 2}));
  EXPECT_NEAR(a->max_abs_diff, 0.005, 1e-12);
  EXPECT_TRUE(has_warning(*a, "associated 2 of 4"));
}

TEST(Association, AppliesOffsetAndUnsortedEstimate) {
  AssociationOptions o;
  o.offset = 10.0;
  const auto a = associate(stamps({10.0, 11.0, 12.0}), stamps({2.0, 0.0, 1.0}), o);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->est_indices, (std::vector<std::size_t>{1, 2, 0}));
}

TEST(Association, IsOneToOneKeepingTheNearest) {
  // Both reference stamps are within 0.01 s of the single estimate; the nearer one wins.
  const auto a = associate(stamps({0.0, 0.004}), stamps({0.003}));
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->ref_indices, (std::vector<std::size_t>{1}));
  EXPECT_EQ(a->est_indices, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(has_warning(*a, "only 1 pose associated"));
  EXPECT_TRUE(has_warning(*a, "competed"));
}

TEST(Association, EmptyAndNoOverlapAreErrors) {
  EXPECT_NE(associate(Trajectory{}, stamps({1.0})).error().find("reference"), std::string::npos);
  EXPECT_NE(associate(stamps({1.0}), Trajectory{}).error().find("estimated"), std::string::npos);
  const auto none = associate(stamps({0.0, 1.0}), stamps({100.0, 101.0}));
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("no matching stamps"), std::string::npos);
  EXPECT_NE(none.error().find("[100, 101] s"), std::string::npos) << none.error();
}

TEST(Association, ReducesTrajectories) {
  const auto a = associate_trajectories(stamps({0.0, 1.0, 2.0}), stamps({1.0, 2.0, 3.0}));
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_EQ(a->ref.size(), 2u);
  EXPECT_DOUBLE_EQ(a->ref.poses[0].stamp, 1.0);
  EXPECT_DOUBLE_EQ(a->est.poses[1].stamp, 2.0);
}

TEST(StampIndex, FindsNearestOrNothing) {
  const StampIndex index(stamps({3.0, 1.0, 2.0}));
  double diff = -1;
  EXPECT_EQ(index.nearest(1.9, 0.2, &diff).value(), 2u);
  EXPECT_NEAR(diff, 0.1, 1e-12);
  EXPECT_FALSE(index.nearest(5.0, 0.5).has_value());
  EXPECT_EQ(index.nearest(1.5, 1.0).value(), 1u);  // tie: the earlier stamp
}

}  // namespace
}  // namespace agrimap::eval
