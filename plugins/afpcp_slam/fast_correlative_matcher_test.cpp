#include "fast_correlative_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry2d.h"
#include "local_slam.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

ScoreField room_field() {
  const LocalSlamOptions o;
  ProbabilityGrid grid(0.05);
  grid.insert(range_data_from_scan(testing::scan_of_room({}, 0.0), o), Pose2{}, o.hit_probability,
              o.miss_probability);
  return ScoreField::likelihood(grid, 0.05, 0.3);
}

// Level k at c is the maximum of the field over [c, c + 2^k)^2, the outside value beyond it.
float brute_level(const ScoreField& f, int k, int cx, int cy) {
  float v = -1.0f;
  for (int y = cy; y < cy + (1 << k); ++y) {
    for (int x = cx; x < cx + (1 << k); ++x) v = std::max(v, f.value(x, y));
  }
  return v;
}

TEST(PrecomputedGrids, EveryLevelIsTheBlockMaximumAlsoOverARegionAndAtItsEdges) {
  const ScoreField f = room_field();
  const PrecomputedGrids whole(f, 5);
  const CellBox region{10, 7, 43, 30};
  const PrecomputedGrids part(f, 5, region);
  for (int k = 0; k < 5; ++k) {
    for (int y = -20; y < f.height() + 5; y += 3) {
      for (int x = -20; x < f.width() + 5; x += 3) {
        ASSERT_FLOAT_EQ(whole.value(k, x, y), brute_level(f, k, x, y)) << k << " " << x << " " << y;
      }
    }
    // Inside the region the levels see only the region's cells.
    for (int y = region.y0; y < region.y1; ++y) {
      for (int x = region.x0; x < region.x1; ++x) {
        const int x1 = std::min(x + (1 << k), region.x1), y1 = std::min(y + (1 << k), region.y1);
        const bool clipped = x1 < x + (1 << k) || y1 < y + (1 << k);
        float v = clipped ? f.outside() : -1.0f;
        for (int yy = y; yy < y1; ++yy) {
          for (int xx = x; xx < x1; ++xx) v = std::max(v, f.value(xx, yy));
        }
        ASSERT_FLOAT_EQ(part.value(k, x, y), v) << k << " " << x << " " << y;
      }
    }
  }
  // A region narrower than the level steps (1 x 2 cells, 5 levels) and one outside the field.
  const PrecomputedGrids thin(f, 5, {12, 12, 13, 14});
  EXPECT_FLOAT_EQ(thin.value(4, 12, 12), std::max({f.outside(), f.value(12, 12), f.value(12, 13)}));
  EXPECT_FLOAT_EQ(thin.value(4, 0, 0), f.outside());
  const PrecomputedGrids away(f, 3, {500, 500, 510, 510});
  EXPECT_FLOAT_EQ(away.value(2, 503, 503), f.outside());
}

// The search over levels built only where it can look is the search over the whole field:
// the same pose and score, at any window.
TEST(PrecomputedGrids, SearchOverItsRegionEqualsTheSearchOverTheWholeField) {
  const ScoreField f = room_field();
  const LocalSlamOptions o;
  const auto points = voxel_filter(
      range_data_from_scan(testing::scan_of_room({0.4, -0.25, 6 * kDeg}, 1.0), o).returns, 0.1);
  for (const BranchAndBoundOptions& w :
       {BranchAndBoundOptions{0.6, 8 * kDeg, 0.0, 0.5, 0.8}, BranchAndBoundOptions{1.5, 45 * kDeg},
        BranchAndBoundOptions{0.1, 2 * kDeg, 0.0}}) {
    const Pose2 initial{0.1, 0.05, 1 * kDeg};
    const int depth = 1 + static_cast<int>(std::ceil(std::log2(std::ceil(w.linear_window / 0.05))));
    const CellBox region = search_region(f, points, initial, w, depth);
    EXPECT_LT((region.x1 - region.x0) * (region.y1 - region.y0), f.width() * f.height() * 4);
    PrecomputedGrids part;
    part.assign(f, depth, region);
    const MatchResult a = match_branch_and_bound(PrecomputedGrids(f, depth), points, initial, w);
    const MatchResult b = match_branch_and_bound(part, points, initial, w);
    ASSERT_EQ(a.converged, b.converged);
    EXPECT_DOUBLE_EQ(a.score, b.score);
    EXPECT_DOUBLE_EQ(a.pose.x, b.pose.x);
    EXPECT_DOUBLE_EQ(a.pose.y, b.pose.y);
    EXPECT_DOUBLE_EQ(a.pose.yaw, b.pose.yaw);
  }
  // A field without cells finds nothing, whatever the region.
  const ScoreField empty = ScoreField::probability(ProbabilityGrid(0.05));
  EXPECT_FALSE(
      match_branch_and_bound(PrecomputedGrids(empty, 3), points, {}, {0.2, 0.1, 0.0}).converged);
}

// An exclusion returns the best pose outside the excluded neighbourhoods: never inside one,
// never better than the unrestricted best, at least as good as any allowed pose we try.
TEST(BranchAndBound, ExclusionReturnsTheBestPoseOutsideTheExcludedNeighbourhoods) {
  const ScoreField f = room_field();
  const LocalSlamOptions o;
  const auto points = voxel_filter(
      range_data_from_scan(testing::scan_of_room({0.2, -0.1, 3 * kDeg}, 1.0), o).returns, 0.1);
  const BranchAndBoundOptions w{1.0, 10 * kDeg, 0.0};
  const PrecomputedGrids grids(f, 6);
  const MatchResult first = match_branch_and_bound(grids, points, {}, w);
  ASSERT_TRUE(first.converged);
  EXPECT_NEAR(first.pose.x, 0.2, 0.05);
  EXPECT_NEAR(first.pose.y, -0.1, 0.05);
  const Exclusion excluded{{first.pose}, 0.3, 0.17};
  const MatchResult second = match_branch_and_bound(grids, points, {}, w, &excluded);
  ASSERT_TRUE(second.converged);
  const bool inside = distance(second.pose, first.pose) < 0.3 &&
                      std::abs(angle_difference(second.pose.yaw, first.pose.yaw)) < 0.17;
  EXPECT_FALSE(inside);
  EXPECT_LE(second.score, first.score);
  EXPECT_LT(second.score, first.score - 0.05);  // the room has one right answer
  // Allowed lattice poses just outside the neighbourhood score no more than the answer.
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.35, 0.0), Eigen::Vector2d(-0.35, 0.0),
                                   Eigen::Vector2d(0.0, 0.35), Eigen::Vector2d(0.0, -0.35)}) {
    const Pose2 allowed{first.pose.x + d.x(), first.pose.y + d.y(), first.pose.yaw};
    EXPECT_GE(second.score + 1e-9, field_score(f, points, allowed)) << d.transpose();
  }
  // Excluding the whole window leaves nothing.
  const Exclusion all{{first.pose}, 10.0, M_PI};
  EXPECT_FALSE(match_branch_and_bound(grids, points, {}, w, &all).converged);
}

}  // namespace
}  // namespace agrimap::afpcp
