#include "free_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "local_slam.h"
#include "test_scenes.h"

namespace agrimap::afpcp {
namespace {

// A wall across x = 3.02 m (mid-cell), seen from the origin by a dense scan (every wall cell
// hit within +-45 deg), as a one-scan submap.
struct Wall {
  LocalSlamOptions o;
  RangeData scan;
  ProbabilityGrid grid{0.05};
  Wall() {
    o.range_max = 30.0;
    o.voxel_size = 0.0;
    const testing::Segments wall = {{{3.02, -10.0}, {3.02, 10.0}}};
    scan = range_data_from_scan(testing::scan_of(wall, {}, 0.0, 7200), o);
    grid.insert(scan, {}, o.hit_probability, o.miss_probability);
  }
  // The returns within +-45 deg, whose beams meet the wall where it was hit densely.
  std::vector<Eigen::Vector2d> front() const {
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : scan.returns) {
      if (std::abs(std::atan2(p.y(), p.x())) < M_PI / 4) out.push_back(p);
    }
    return out;
  }
};

TEST(BeamConflict, BeamsThroughAWallCountReturnsAtOrBeforeItDoNot) {
  const Wall w;
  const auto returns = w.front();
  ASSERT_GT(returns.size(), 1500u);
  const double margin = 0.15;
  // Where it was taken, and pulled back 1 m (its returns then end before the wall): none.
  EXPECT_EQ(beam_conflict_share(w.grid, returns, {}, margin), 0.0);
  EXPECT_EQ(beam_conflict_share(w.grid, returns, {-1.0, 0.0, 0.0}, margin), 0.0);
  // Pushed 1 m forward, every beam crosses the wall a third of its length before its return.
  EXPECT_GT(beam_conflict_share(w.grid, returns, {1.0, 0.0, 0.0}, margin), 0.99);
  // 5 cm forward the returns sit just behind the wall (at most 0.1 m along the beam): inside
  // the margin, not without it.
  EXPECT_EQ(beam_conflict_share(w.grid, returns, {0.05, 0.0, 0.0}, margin), 0.0);
  EXPECT_GT(beam_conflict_share(w.grid, returns, {0.05, 0.0, 0.0}, 0.0), 0.99);
  // Nothing to check: no returns, or an empty grid.
  EXPECT_EQ(beam_conflict_share(w.grid, {}, {}, margin), 0.0);
  EXPECT_EQ(beam_conflict_share(ProbabilityGrid(0.05), returns, {1.0, 0.0, 0.0}, margin), 0.0);
}

}  // namespace
}  // namespace agrimap::afpcp
