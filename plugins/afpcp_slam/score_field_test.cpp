#include "score_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "correlative_matcher.h"
#include "fast_correlative_matcher.h"
#include "local_slam.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A young submap: one scan of the room from the identity pose, as a keyframe log gives it.
ProbabilityGrid one_scan_submap(const LocalSlamOptions& o) {
  ProbabilityGrid grid(0.05);
  grid.insert(range_data_from_scan(testing::scan_of_room({}, 0.0), o), Pose2{}, o.hit_probability,
              o.miss_probability);
  return grid;
}

TEST(ScoreField, LikelihoodFallsWithDistanceToOccupiedAndSeparatesFreeFromUnknown) {
  // One beam along +x ending mid-cell at (2.025, 0.025): one hit cell, free cells before it.
  ProbabilityGrid grid(0.05);
  RangeData beam;
  beam.returns.push_back({2.025, 0.025});
  grid.insert(beam, Pose2{}, 0.55, 0.49);
  const Eigen::Vector2i hit = grid.cell({2.025, 0.025});
  ASSERT_GT(grid.raw(hit.x(), hit.y()), 0.5f);
  const double sigma = 0.05;  // one cell
  const ScoreField f = ScoreField::likelihood(grid, sigma, 0.3);
  EXPECT_FLOAT_EQ(f.value(hit.x(), hit.y()), 1.0f);
  // Free cells on the beam: exp(-d^2 / 2 sigma^2) of d = 1 cell; nothing within 4 sigma of
  // the cell at 1 m.
  ASSERT_LT(grid.raw(hit.x() - 1, hit.y()), 0.5f);
  EXPECT_NEAR(f.value(hit.x() - 1, hit.y()), std::exp(-0.5), 1e-5);
  const Eigen::Vector2i far = grid.cell({1.025, 0.025});
  ASSERT_GT(grid.raw(far.x(), far.y()), 0.0f);
  EXPECT_FLOAT_EQ(f.value(far.x(), far.y()), 0.0f);
  // Unknown cells beside the hit: the larger of the likelihood and the floor.
  ASSERT_EQ(grid.raw(hit.x(), hit.y() + 1), 0.0f);
  EXPECT_NEAR(f.value(hit.x(), hit.y() + 1), std::exp(-0.5), 1e-5);
  EXPECT_NEAR(f.value(hit.x() + 1, hit.y() + 1), std::exp(-1.0), 1e-5);
  EXPECT_FLOAT_EQ(f.value(hit.x(), hit.y() + 2), 0.3f);  // exp(-2) = 0.135 < 0.3
  EXPECT_FLOAT_EQ(f.value(-100, -100), 0.3f);
  // The probability field is the matchers' probability, unknown and outside 0.1.
  const ScoreField p = ScoreField::probability(grid);
  EXPECT_FLOAT_EQ(p.value(hit.x(), hit.y()), grid.probability(hit.x(), hit.y()));
  EXPECT_FLOAT_EQ(p.value(far.x(), far.y()), 0.49f);
  EXPECT_FLOAT_EQ(p.value(hit.x(), hit.y() + 2), kMinProbability);
  EXPECT_FLOAT_EQ(p.value(-100, -100), kMinProbability);
}

// Local SLAM builds the field only over what its search and refinement can read: there it
// must equal the whole field (the distances reach beyond the region), elsewhere it reads as
// the outside value.
TEST(ScoreField, LikelihoodOverARegionEqualsTheWholeFieldInsideIt) {
  const LocalSlamOptions o;
  const ProbabilityGrid grid = one_scan_submap(o);
  const ScoreField whole = ScoreField::likelihood(grid, 0.05, 0.3);
  // The region ends 2 cells short of the pillar's face at x = 1.25 m (so some of its values
  // depend on a wall outside it) and runs past the grid's top edge.
  const Eigen::Vector2i c = grid.cell({1.2, 1.5});
  const CellBox region{c.x() - 30, c.y() - 12, c.x(), c.y() + 400};
  const ScoreField part = ScoreField::likelihood(grid, 0.05, 0.3, &region);
  const CellBox held = part.cells();
  EXPECT_EQ(held.x0, region.x0);
  EXPECT_EQ(held.y1, grid.height());  // clipped to the grid
  int walls = 0;
  for (int y = held.y0 - 5; y < held.y1 + 5; ++y) {
    for (int x = held.x0 - 5; x < held.x1 + 5; ++x) {
      const bool inside = x >= held.x0 && x < held.x1 && y >= held.y0 && y < held.y1;
      ASSERT_FLOAT_EQ(part.value(x, y), inside ? whole.value(x, y) : part.outside())
          << x << " " << y;
      walls += inside && whole.value(x, y) == 1.0f ? 1 : 0;
    }
  }
  EXPECT_GT(walls, 5);                                // the room's top wall
  EXPECT_GT(part.value(region.x1 - 1, c.y()), 0.1f);  // near the pillar outside the region
  const CellBox nowhere{-50, -50, -40, -40};
  EXPECT_TRUE(ScoreField::likelihood(grid, 0.05, 0.3, &nowhere).empty());
}

TEST(ScoreField, BranchAndBoundWithAPriorEqualsTheExhaustiveSearch) {
  const LocalSlamOptions o;
  const ScoreField f = ScoreField::likelihood(one_scan_submap(o), 0.05, 0.3);
  const auto points = voxel_filter(
      range_data_from_scan(testing::scan_of_room({0.4, -0.25, 6 * kDeg}, 1.0), o).returns, 0.1);
  const Pose2 initial{0.1, 0.05, 1 * kDeg};
  const CorrelativeOptions window{0.6, 8 * kDeg, 0.5, 0.8};
  const PrecomputedGrids grids(f, 5);
  const MatchResult bb = match_branch_and_bound(grids, points, initial,
                                                {window.linear_window, window.angular_window, 0.0,
                                                 window.translation_cost, window.rotation_cost});
  const MatchResult brute = match_correlative(f, points, initial, window);
  ASSERT_TRUE(bb.converged);
  EXPECT_NEAR(bb.score, brute.score, 1e-6);
  EXPECT_NEAR(bb.pose.x, brute.pose.x, 1e-9);
  EXPECT_NEAR(bb.pose.y, brute.pose.y, 1e-9);
  EXPECT_NEAR(bb.pose.yaw, brute.pose.yaw, 1e-9);
  EXPECT_NEAR(bb.pose.x, 0.4, 0.05);
  EXPECT_NEAR(bb.pose.y, -0.25, 0.05);
}

// Keyframes 0.8 m apart seen with a 3.5 m range: half of the second scan falls where the
// one-scan submap knows nothing. The likelihood field lets local SLAM find the step.
TEST(ScoreField, ScanOnlyLocalSlamFindsAKeyframeStepIntoUnmappedSpace) {
  const Pose2 second{0.8, 0.2, 10 * kDeg};
  auto run = [&](bool likelihood) {
    LocalSlamOptions o;
    o.range_max = 3.5;
    o.correlative_branch_and_bound = true;
    o.correlative = {1.2, 20 * kDeg, 0.1, 0.1};
    o.match_score = likelihood ? MatchScore::kLikelihood : MatchScore::kProbability;
    return testing::second_keyframe(second, o);
  };
  const Pose2 found = run(true);
  EXPECT_NEAR(found.x, second.x, 0.03);
  EXPECT_NEAR(found.y, second.y, 0.03);
  EXPECT_NEAR(found.yaw, second.yaw, 1.0 * kDeg);
  // Cartographer's probability score pulls the scan back into the mapped area (~1 m here):
  // one miss (0.49) scores nearly as much as one hit (0.55) and far more than unknown (0.1).
  EXPECT_GT(distance(run(false), second), 0.5) << "the probability score really fails here";
}

}  // namespace
}  // namespace agrimap::afpcp
