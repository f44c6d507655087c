// The second hypothesis after a doubtful match (branch_frames), on the synthetic room: a
// planted wrong match is doubtful, its runner-up is the right pose, and local SLAM takes it
// once the frames after it score better from there; with no doubtful match nothing changes.
#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Keyframes across the room, ~0.6 m apart, turning a little.
Pose2 truth(int k) { return {0.6 * k, 0.05 * k, 3.0 * kDeg * k}; }

struct Frames {
  std::vector<LocalSlamUpdate> updates;
  std::shared_ptr<const LocalSlamState> state;
};

Frames run_frames(const LocalSlamOptions& o, int frames) {
  Frames r;
  const OdometryTrack none;
  for (int k = 0; k < frames; ++k) {
    r.updates.push_back(add_scan(r.state, testing::scan_of_room(truth(k), k), none, o));
    r.state = r.updates.back().state;
  }
  return r;
}

double error(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(LocalSlamBranch, APlantedMatchsRunnerUpIsTheRightPose) {
  LocalSlamOptions o = testing::scan_only_options();
  o.plant.scan = 2;
  const Frames r = run_frames(o, 3);
  const MatchQuality& q = r.updates[2].quality;
  ASSERT_TRUE(r.updates[2].planted);
  ASSERT_TRUE(q.has_runner_up);
  EXPECT_TRUE(is_doubtful(q, o.doubt));
  // The planted pose is 0.5 m / 10 deg off; the runner-up lies on the true pose's lattice cell.
  EXPECT_GT(error(r.updates[2].pose, truth(2)), 0.4);
  EXPECT_LT(error(q.runner_up_pose, truth(2)), 0.08);
  EXPECT_LT(std::abs(angle_difference(q.runner_up_pose.yaw, truth(2).yaw)), 2 * kDeg);
}

// Two scans per submap, so the frames after the planted one are matched against a submap that
// holds it: from the wrong pose they score 2.820 over three frames, from the runner-up 2.907
// (measured). With 35 scans per submap the older submap never saw the wrong scan, both score
// alike (2.887 / 2.943, under the 0.06 needed) and the first match is kept.
TEST(LocalSlamBranch, TheRunnerUpIsTakenAndTheDoubtfulFrameReplaced) {
  LocalSlamOptions o = testing::scan_only_options();
  o.plant.scan = 2;
  o.branch_frames = 3;
  o.scans_per_submap = 2;
  const Frames r = run_frames(o, 7);
  EXPECT_EQ(r.updates[2].branch, BranchEvent::kStarted);
  ASSERT_EQ(r.updates[5].branch, BranchEvent::kTookRunnerUp);
  EXPECT_EQ(r.updates[5].decided.frame, 2);
  EXPECT_EQ(r.updates[5].decided.compared, 3);
  EXPECT_GT(r.updates[5].decided.other_score,
            r.updates[5].decided.kept_score + 3 * o.doubt.min_margin);
  EXPECT_EQ(r.state->branches_followed, 1);
  EXPECT_EQ(r.state->branches_taken, 1);
  EXPECT_EQ(r.state->branch, nullptr);
  // Frame 2 in the state is at the runner-up now, and every frame is near the truth.
  ASSERT_EQ(r.state->frames.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_LT(error(r.state->frames[k].local_pose, truth(k)), 0.08) << "frame " << k;
  }
}

TEST(LocalSlamBranch, WithoutADoubtfulMatchTheRunIsUnchanged) {
  LocalSlamOptions o = testing::scan_only_options();
  const Frames plain = run_frames(o, 6);
  o.branch_frames = 3;
  const Frames branched = run_frames(o, 6);
  EXPECT_EQ(branched.state->branches_followed, 0);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(branched.state->frames[k].local_pose.x, plain.state->frames[k].local_pose.x);
    EXPECT_EQ(branched.state->frames[k].local_pose.yaw, plain.state->frames[k].local_pose.yaw);
  }
}

// keep_out_score: the planted match (0.5 m / 10 deg off, doubtful, scoring far under the
// frames before it) keeps its scan out of the submaps; its node and pose stay. Matches that are
// not doubtful never are, however high the share, and 0 turns it off.
TEST(LocalSlamKeepOut, ADoubtfulMisfitIsKeptOutAndOthersAreNot) {
  LocalSlamOptions o = testing::scan_only_options();
  o.plant.scan = 6;
  o.keep_out_score = 0.9;
  const Frames r = run_frames(o, 9);
  ASSERT_TRUE(r.updates[6].planted);
  EXPECT_TRUE(r.updates[6].kept_out);
  EXPECT_LT(r.updates[6].quality.score, 0.9 * r.updates[6].recent_median);
  EXPECT_TRUE(r.state->nodes[6].kept_out);
  for (int k : {0, 1, 2, 3, 4, 5, 7, 8}) EXPECT_FALSE(r.updates[k].kept_out) << k;
  o.keep_out_score = 0.0;
  for (const auto& up : run_frames(o, 9).updates) EXPECT_FALSE(up.kept_out);
  o.plant.scan = -1;
  o.keep_out_score = 1.0;
  for (const auto& up : run_frames(o, 9).updates) {
    EXPECT_FALSE(is_doubtful(up.quality, o.doubt));
    EXPECT_FALSE(up.kept_out);
  }
}

}  // namespace
}  // namespace agrimap::afpcp
