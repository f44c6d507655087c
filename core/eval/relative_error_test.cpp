#include "eval/relative_error.h"

#include <gtest/gtest.h>

#include "eval/test_helpers.h"

namespace agrimap::eval {
namespace {

using testing::deg;
using testing::line;
using testing::make_pose;

TEST(RelativeTrajectoryError, MaizeTable4Row) {
  // 48-day maize run: 34.44 m path, 0.30 m from the goal -> 0.87 % (Table 4 prints 0.88 %
  // from unrounded distances).
  const Trajectory ref = line(101, 0.3444);
  Trajectory est = ref;
  est.poses.back().T_world_body.translation() += Eigen::Vector3d(0.0, 0.30, 0.0);
  const auto r = compute_relative_trajectory_error(ref, est);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->path_length, 34.44, 1e-9);
  EXPECT_NEAR(r->goal_distance, 0.30, 1e-12);
  EXPECT_NEAR(r->percent, 100.0 * 0.30 / 34.44, 1e-9);
}

TEST(RelativeTrajectoryError, OriginAlignmentAndFullReferencePath) {
  // A 10 Hz reference, an estimate at 1 Hz in its own frame (turned 90 deg, shifted).
  const Trajectory ref = line(101, 0.1, 0.1);  // 10 m in 10 s
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg(90), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(7, 7, 0);
  Trajectory est = testing::transformed(line(11, 1.0, 1.0), T);
  est.poses.back().T_world_body.translation() += T.linear() * Eigen::Vector3d(0, 0.5, 0);
  RelativeTrajectoryErrorOptions o;
  o.alignment = Alignment::kOrigin;
  const auto r = compute_relative_trajectory_error(ref, est, o);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->associated, 11u);
  EXPECT_NEAR(r->path_length, 10.0, 1e-9);
  EXPECT_NEAR(r->goal_distance, 0.5, 1e-9);
  EXPECT_NEAR(r->percent, 5.0, 1e-7);
}

TEST(RelativeTrajectoryError, ErrorsWithoutPath) {
  EXPECT_FALSE(compute_relative_trajectory_error(line(1), line(1)).ok());
  EXPECT_FALSE(compute_relative_trajectory_error(Trajectory{}, line(3)).ok());
}

TEST(Relations, ParseFormatRoundTrip) {
  const auto rel = parse_relations(
      "# comment\n1.0 2.0 0.5 -0.25 0.1 0.01 -0.02 3.0\n\n3 4 1 0 0 0 0 0  # trailing\n", "r");
  ASSERT_TRUE(rel.ok()) << rel.error();
  ASSERT_EQ(rel->size(), 2u);
  EXPECT_NEAR(to_pose2((*rel)[0].T_1_2).yaw, 3.0, 1e-12);
  const auto back = parse_relations(format_relations(*rel), "r2");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_TRUE((*back)[0].T_1_2.isApprox((*rel)[0].T_1_2, 1e-12));
  EXPECT_DOUBLE_EQ((*back)[1].t2, 4.0);
}

TEST(Relations, MalformedLinesNameTheLine) {
  EXPECT_EQ(parse_relations("1 2 0 0 0 0 0 0\n\n1 2 3\n", "rel.txt").error(),
            "rel.txt:3: expected 8 numbers (t1 t2 x y z roll pitch yaw), got 3");
  EXPECT_NE(parse_relations("1 2 x 0 0 0 0 0\n", "rel.txt").error().find("rel.txt:1: 'x'"),
            std::string::npos);
  EXPECT_NE(read_relations("/nonexistent/rel.txt").error().find("/nonexistent/rel.txt"),
            std::string::npos);
}

TEST(Relations, SampledAlongTheReference) {
  const auto rel = sample_relations(line(11, 0.5), 1.0);  // poses 0 2 4 6 8 10
  ASSERT_EQ(rel.size(), 5u);
  EXPECT_DOUBLE_EQ(rel[0].t1, 0.0);
  EXPECT_DOUBLE_EQ(rel[0].t2, 2.0);
  EXPECT_TRUE(rel[4].T_1_2.translation().isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(RelationError, KuemmerleTranslationAndRotation) {
  const auto relations = sample_relations(line(11, 0.5), 1.0);  // 5 relations of 1 m
  // 10 % scale drift, no turn: each relation is 1.1 m instead of 1 m.
  const auto t = compute_relation_error(line(11, 0.55), relations);
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_EQ(t->used, 5u);
  EXPECT_NEAR(t->translation.max, 0.1, 1e-9);
  EXPECT_NEAR(t->translation.rmse * t->translation.rmse, 0.01, 1e-9);  // eps_trans [m^2]
  EXPECT_NEAR(t->rotation.max, 0.0, 1e-9);
  // Heading drift of 1 deg per pose: each relation spans two poses, 2 deg.
  Trajectory turning = line(11, 0.5);
  for (int k = 0; k < 11; ++k) {
    turning.poses[k].T_world_body.linear() =
        Eigen::AngleAxisd(deg(k), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const auto r = compute_relation_error(turning, relations);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->rotation.min, 2.0, 1e-9);
  EXPECT_NEAR(r->rotation.max, 2.0, 1e-9);
}

TEST(RelationError, YawAcrossPiAndSkippedRelations) {
  Trajectory est;
  est.poses.push_back(make_pose(0, 0, 0, 0, 0));
  est.poses.push_back(make_pose(1, 0, 0, 0, deg(-179)));
  Relation rel;
  rel.t1 = 0;
  rel.t2 = 1;
  rel.T_1_2.linear() = Eigen::AngleAxisd(deg(179), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Relation far = rel;
  far.t2 = 50;
  const auto r = compute_relation_error(est, {rel, far});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->rotation.max, 2.0, 1e-9);
  EXPECT_EQ(r->skipped, 1u);
  EXPECT_FALSE(r->warnings.empty());
  EXPECT_FALSE(compute_relation_error(est, {far}).ok());
  EXPECT_FALSE(compute_relation_error(est, {}).ok());
}

}  // namespace
}  // namespace agrimap::eval
