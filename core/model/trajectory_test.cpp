#include "model/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace agrimap {
namespace {

constexpr double kPi = 3.14159265358979323846;

Trajectory sample() {
  Trajectory t;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Quaterniond q(
        Eigen::AngleAxisd(0.3 * k + 0.1, Eigen::Vector3d(1, 2, 3).normalized()));
    t.poses.push_back(
        Pose3::from(1690000000.123456 + 0.1 * k, Eigen::Vector3d(0.1 * k, -2.5 + k, 1e-3 * k), q));
  }
  return t;
}

std::string temp_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("agrimap_model_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void expect_same_poses(const Trajectory& a, const Trajectory& b, bool same_stamps = true) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (same_stamps) {
      EXPECT_EQ(a.poses[k].stamp, b.poses[k].stamp);
    }
    EXPECT_TRUE(a.poses[k].T_world_body.isApprox(b.poses[k].T_world_body, 1e-12)) << k;
  }
}

TEST(Tum, RoundTripsThroughAFile) {
  const Trajectory t = sample();
  const std::string path = temp_path("traj.tum");
  ASSERT_TRUE(write_tum(t, path).ok());
  auto back = read_tum(path);
  ASSERT_TRUE(back.ok()) << back.error();
  expect_same_poses(t, *back);
  EXPECT_EQ(format_tum(t), format_tum(sample()));  // deterministic text for identical input
  // Written atomically: no temporary file left beside it.
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(Tum, ParsesCommentsBlankLinesAndCommas) {
  const auto t =
      parse_tum("# header\n\n1.5 1 2 3 0 0 0 1\n2.5,1,2,3,0,0,0.7071068,0.7071068 # c\n", "x.tum");
  ASSERT_TRUE(t.ok()) << t.error();
  ASSERT_EQ(t->size(), 2u);
  EXPECT_DOUBLE_EQ(t->poses[1].stamp, 2.5);
  EXPECT_NEAR(to_pose2(t->poses[1].T_world_body).yaw, kPi / 2, 1e-6);
}

TEST(Tum, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(parse_tum("1 0 0 0 0 0 0 1\n# c\n2 0 0 0 0 0 1\n", "run.tum").error(),
            "run.tum:3: expected 8 numbers (timestamp tx ty tz qx qy qz qw), got 7");
  EXPECT_EQ(parse_tum("1 0 0 abc 0 0 0 1\n", "run.tum").error(),
            "run.tum:1: 'abc' is not a finite number");
  EXPECT_NE(parse_tum("1 0 0 0 0 0 0 0\n", "run.tum").error().find("run.tum:1: quaternion"),
            std::string::npos);
  EXPECT_FALSE(parse_tum("1 0 0 nan 0 0 0 1\n", "run.tum").ok());
  EXPECT_NE(read_tum("/nonexistent/run.tum").error().find("/nonexistent/run.tum"),
            std::string::npos);
  EXPECT_FALSE(write_tum(sample(), "/nonexistent/dir/run.tum").ok());
}

TEST(Kitti, RoundTripsWithFrameIndexStamps) {
  const Trajectory t = sample();
  const std::string path = temp_path("poses.txt");
  ASSERT_TRUE(write_kitti(t, path).ok());
  auto back = read_kitti(path);
  ASSERT_TRUE(back.ok()) << back.error();
  expect_same_poses(t, *back, false);
  EXPECT_DOUBLE_EQ(back->poses[3].stamp, 3.0);
}

TEST(Kitti, MalformedLinesNameTheLine) {
  const std::string ok = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  EXPECT_EQ(parse_kitti(ok + ok + "1 0 0 0\n", "00.txt").error(),
            "00.txt:3: expected 12 numbers (3x4 pose matrix, row-major), got 4");
  EXPECT_NE(parse_kitti("-1 0 0 0 0 1 0 0 0 0 1 0\n", "00.txt").error().find("00.txt:1: 3x3"),
            std::string::npos);
}

TEST(Kitti, ReorthonormalisesRotation) {
  const auto t = parse_kitti("1.0001 0 0 5 0 0.9999 0 6 0 0 1 7\n", "k");
  ASSERT_TRUE(t.ok()) << t.error();
  const Eigen::Matrix3d R = t->poses[0].T_world_body.rotation();
  EXPECT_TRUE((R * R.transpose()).isIdentity(1e-12));
  EXPECT_TRUE(t->poses[0].position().isApprox(Eigen::Vector3d(5, 6, 7)));
}

TEST(Se2, WrapsAnglesAcrossPi) {
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(angle_difference(179 * kPi / 180, -179 * kPi / 180), -2 * kPi / 180, 1e-12);
  EXPECT_NEAR(angle_difference(-179 * kPi / 180, 179 * kPi / 180), 2 * kPi / 180, 1e-12);
}

TEST(Se2, PoseConversionsRoundTrip) {
  const Pose2 p{1.5, -2.0, -3.0};
  const Pose2 back = to_pose2(to_isometry(p, 0.7));
  EXPECT_NEAR(back.x, 1.5, 1e-12);
  EXPECT_NEAR(back.y, -2.0, 1e-12);
  EXPECT_NEAR(back.yaw, -3.0, 1e-12);
  EXPECT_NEAR(to_isometry(p, 0.7).translation().z(), 0.7, 1e-15);
}

TEST(Trajectory, PathLengthSortednessAndBytes) {
  Trajectory t;
  EXPECT_EQ(t.path_length(), 0.0);
  const std::size_t empty_bytes = product_bytes(t);
  for (int k = 0; k < 4; ++k) {
    t.poses.push_back(
        Pose3::from(k, Eigen::Vector3d(3.0 * k, 4.0 * k, 0), Eigen::Quaterniond::Identity()));
  }
  EXPECT_DOUBLE_EQ(t.path_length(), 15.0);
  EXPECT_TRUE(t.is_sorted());
  std::swap(t.poses[0], t.poses[1]);
  EXPECT_FALSE(t.is_sorted());
  EXPECT_GE(product_bytes(t), empty_bytes + 4 * sizeof(Pose3));
}

}  // namespace
}  // namespace agrimap
