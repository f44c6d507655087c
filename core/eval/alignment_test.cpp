#include "eval/alignment.h"

#include <gtest/gtest.h>

#include "eval/test_helpers.h"

namespace agrimap::eval {
namespace {

using testing::deg;
using testing::make_pose;
using testing::transformed;
using testing::wiggly;

Eigen::Isometry3d known_transform() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(deg(40), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(deg(-15), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(deg(25), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(5.0, -3.0, 1.5);
  return T;
}

double max_position_error(const Trajectory& a, const Trajectory& b) {
  double e = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    e = std::max(e, (a.poses[k].position() - b.poses[k].position()).norm());
  }
  return e;
}

TEST(Alignment, Se3RecoversAKnownRigidTransform) {
  const Trajectory ref = wiggly(30);
  const Eigen::Isometry3d T = known_transform();
  const Trajectory est = transformed(ref, T.inverse());  // est in a frame moved by T^-1
  const auto a = estimate_alignment(ref, est, Alignment::kSE3);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_TRUE(a->T_ref_est.isApprox(T, 1e-9)) << a->T_ref_est.matrix();
  EXPECT_DOUBLE_EQ(a->scale, 1.0);
  const Trajectory aligned = apply_alignment(est, *a);
  EXPECT_LT(max_position_error(aligned, ref), 1e-9);
  EXPECT_TRUE(aligned.poses[7].T_world_body.isApprox(ref.poses[7].T_world_body, 1e-9));
}

TEST(Alignment, Sim3RecoversAKnownScale) {
  const Trajectory ref = wiggly(30);
  Trajectory est = transformed(ref, known_transform().inverse());
  for (Pose3& p : est.poses) p.T_world_body.translation() /= 2.5;  // monocular-like scale
  const auto a = estimate_alignment(ref, est, Alignment::kSim3);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_NEAR(a->scale, 2.5, 1e-9);
  EXPECT_LT(max_position_error(apply_alignment(est, *a), ref), 1e-9);
  // SE(3) cannot undo the scale.
  const auto rigid = estimate_alignment(ref, est, Alignment::kSE3);
  ASSERT_TRUE(rigid.ok());
  EXPECT_GT(max_position_error(apply_alignment(est, *rigid), ref), 0.1);
}

TEST(Alignment, Se2RecoversYawAndPlanarShiftOnly) {
  const Trajectory ref = wiggly(20);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg(170), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.0, 2.0, 0.0);
  const Trajectory est = transformed(ref, T.inverse());
  const auto a = estimate_alignment(ref, est, Alignment::kSE2);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_TRUE(a->T_ref_est.isApprox(T, 1e-9));
  EXPECT_NEAR(to_pose2(a->T_ref_est).yaw, deg(170), 1e-9);
  EXPECT_DOUBLE_EQ(a->T_ref_est.translation().z(), 0.0);
}

TEST(Alignment, OriginMovesTheFirstPoseOntoTheReference) {
  const Trajectory ref = wiggly(5);
  const Trajectory est = transformed(ref, known_transform());
  const auto a = estimate_alignment(ref, est, Alignment::kOrigin);
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_LT(max_position_error(apply_alignment(est, *a), ref), 1e-9);
}

TEST(Alignment, TooFewOrDegeneratePosesAreErrors) {
  Trajectory one;
  one.poses.push_back(make_pose(0, 1, 2));
  EXPECT_NE(estimate_alignment(one, one, Alignment::kSE3).error().find("at least 3"),
            std::string::npos);
  EXPECT_FALSE(estimate_alignment(one, one, Alignment::kSE2).ok());
  EXPECT_TRUE(estimate_alignment(one, one, Alignment::kOrigin).ok());
  EXPECT_TRUE(estimate_alignment(one, one, Alignment::kNone).ok());
  Trajectory same;
  for (int k = 0; k < 4; ++k) same.poses.push_back(make_pose(k, 1, 2, 3));
  EXPECT_NE(estimate_alignment(same, same, Alignment::kSim3).error().find("coincide"),
            std::string::npos);
  EXPECT_FALSE(estimate_alignment(wiggly(4), wiggly(5), Alignment::kSE3).ok());
}

TEST(Alignment, CollinearPositionsWarn) {
  const Trajectory line = testing::line(5);
  const auto a = estimate_alignment(line, line, Alignment::kSE3);
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_NE(a->warnings[0].find("collinear"), std::string::npos);
}

TEST(Alignment, ParsesNames) {
  EXPECT_EQ(parse_alignment("sim3").value(), Alignment::kSim3);
  EXPECT_EQ(std::string(to_string(Alignment::kSE2)), "se2");
  EXPECT_NE(parse_alignment("affine").error().find("'affine'"), std::string::npos);
}

}  // namespace
}  // namespace agrimap::eval
