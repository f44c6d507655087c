#include "match_quality.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The second of two keyframes of the room, 0.8 m and 5 deg from the first.
LocalSlamUpdate second(const LocalSlamOptions& o) {
  const OdometryTrack none;
  auto a = add_scan(nullptr, testing::scan_of_room({}, 0.0), none, o);
  EXPECT_FALSE(a.quality.measured);  // nothing to match the first scan against
  return add_scan(a.state, testing::scan_of_room({0.8, 0.1, 5 * kDeg}, 1.0), none, o);
}

TEST(MatchQuality, ARightMatchLeadsTheNextBestPoseAndIsNotDoubtful) {
  const LocalSlamUpdate up = second(testing::scan_only_options());
  ASSERT_TRUE(up.quality.measured);
  EXPECT_NEAR(up.pose.x, 0.8, 0.05);
  EXPECT_GT(up.quality.score, 0.7);
  EXPECT_GT(up.quality.margin, 0.2);           // measured 0.308 (score 0.926)
  EXPECT_LT(up.quality.conflict_share, 0.05);  // measured 0.021
  EXPECT_FALSE(is_doubtful(up.quality, DoubtOptions{}));
  ASSERT_EQ(up.state->nodes.size(), 2u);
  EXPECT_DOUBLE_EQ(up.state->nodes[1].quality.margin, up.quality.margin);
}

// The planted failure moves the match 0.5 m forward and 10 deg: the pose it keeps scores
// below the right one (a negative margin) and sends beams through the walls: doubtful.
TEST(MatchQuality, APlantedWrongMatchIsDoubtful) {
  LocalSlamOptions o = testing::scan_only_options();
  o.plant.scan = 1;
  const LocalSlamUpdate right = second(testing::scan_only_options());
  const LocalSlamUpdate up = second(o);
  ASSERT_TRUE(up.planted);
  const Pose2 d = compose(inverse(right.pose), up.pose);
  EXPECT_NEAR(d.x, 0.5, 1e-9);
  EXPECT_NEAR(d.y, 0.0, 1e-9);
  EXPECT_NEAR(d.yaw, 10 * kDeg, 1e-9);
  EXPECT_LT(up.quality.margin, -0.3);          // measured -0.506 (score 0.420)
  EXPECT_GT(up.quality.conflict_share, 0.25);  // measured 0.318 (under the 0.4 bound)
  EXPECT_TRUE(is_doubtful(up.quality, DoubtOptions{}));
}

TEST(MatchQuality, StretchesAreRunsOfDoubtfulNodesWithTheirWorstFigures) {
  auto q = [](double margin, double share) {
    MatchQuality m;
    m.measured = true;
    m.margin = margin;
    m.conflict_share = share;
    return m;
  };
  // Nodes 1-2 and 4 are doubtful (margin 0.01 < 0.02, share 0.45 > 0.4, margin -0.2); the
  // unmeasured node 5 is not.
  const std::vector<MatchQuality> nodes = {q(0.2, 0.0), q(0.01, 0.1), q(0.1, 0.45),
                                           q(0.3, 0.0), q(-0.2, 0.0), MatchQuality{}};
  const auto s = doubtful_stretches(nodes, DoubtOptions{});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].first, 1);
  EXPECT_EQ(s[0].last, 2);
  EXPECT_DOUBLE_EQ(s[0].min_margin, 0.01);
  EXPECT_DOUBLE_EQ(s[0].max_conflict_share, 0.45);
  EXPECT_EQ(s[1].first, 4);
  EXPECT_EQ(s[1].last, 4);
  EXPECT_EQ(describe(s[0], {0.0, 10.0, 12.5}),
            "doubtful trajectory: nodes 1-2 (t 10.0-12.5 s), margin to the next-best pose 0.010, "
            "45 % of the beams through walls");
}

}  // namespace
}  // namespace agrimap::afpcp
