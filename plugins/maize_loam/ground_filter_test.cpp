// The piecewise ground filter on a synthetic sloped plane with planted stalks: precision and
// recall of the ground class, the slice edges of formulas 1-2, and the Table 3 modes.
#include "ground_filter.h"

#include <gtest/gtest.h>

#include "eval/ground_filter.h"
#include "test_field.h"

namespace agrimap::maize {
namespace {

eval::GroundFilterMetrics metrics(const testing::Field& f, const GroundResult& r) {
  std::vector<bool> pred, truth;
  for (std::size_t i = 0; i < f.kind.size(); ++i) {
    pred.push_back(r.ground[i] != 0);
    truth.push_back(f.kind[i] == testing::kGround);
  }
  auto m = eval::compute_ground_filter_metrics(pred, truth);
  EXPECT_TRUE(m.ok());
  return m.ok() ? *m : eval::GroundFilterMetrics{};
}

TEST(SliceEdges, FollowTheBeamGeometry) {
  GroundOptions o;  // h 1.2 m, lowest beam -25 deg, tilt -10 deg, 3 rings of 40/31 deg
  const auto e = slice_edges(o);
  ASSERT_GE(e.size(), 5u);
  EXPECT_NEAR(e[0], 1.2 * std::tan((90.0 - 35.0) * M_PI / 180.0), 1e-6);  // R_0 = 1.714 m
  EXPECT_NEAR(e[1], 1.2 * std::tan((55.0 + 3 * 40.0 / 31.0) * M_PI / 180.0), 1e-4);
  EXPECT_NEAR(e.back(), std::hypot(10.0, 5.0), 1e-9);
  const auto r = filter_ground(Cloud{}, o);  // the slices start at R_0 (the blind zone)
  ASSERT_EQ(r.slices.size(), e.size() - 1);
  EXPECT_NEAR(r.slices[0].r_min, e[0], 1e-12);
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_GT(e[i], e[i - 1]);
}

TEST(GroundFilter, SlopedPlaneWithStalks) {
  const auto f = testing::make_field({});
  const auto r = filter_ground(f.cloud, GroundOptions{});
  const auto m = metrics(f, r);
  // Stalk points within ground_distance of the ground count as ground: 5 cm of each of the
  // 100 stalks' 70 cm is about 4 % of the 20000 ground points.
  EXPECT_GT(m.precision, 0.93) << m.precision;
  EXPECT_GT(m.recall, 0.97) << m.recall;
  int fitted = 0;
  for (const auto& s : r.slices) fitted += s.fitted;
  EXPECT_GE(fitted, static_cast<int>(r.slices.size()) - 1);
}

// A ground that bends upwards at 5 m: one plane cannot follow it, the slices can.
TEST(GroundFilter, PiecewiseFollowsAKinkThatOnePlaneMisses) {
  testing::FieldSpec s;
  s.kink_x = 5.0;
  s.kink_slope = 0.06;
  const auto f = testing::make_field(s);
  GroundOptions o;
  const auto piecewise = metrics(f, filter_ground(f.cloud, o));
  o.mode = GroundMode::kRansac;
  const auto plain = metrics(f, filter_ground(f.cloud, o));
  o.mode = GroundMode::kIqrLeastSquares;
  const auto lsq = metrics(f, filter_ground(f.cloud, o));
  EXPECT_GT(piecewise.recall, 0.95);
  EXPECT_GT(piecewise.precision, 0.93);
  EXPECT_GT(piecewise.ap, plain.ap + 0.02);
  EXPECT_GT(piecewise.ap, lsq.ap + 0.02);
}

// Between two rows the nearest slices see more leaves than ground: a canopy plane 0.6 m up
// is refused and the level prior kept until a slice continues the ground.
TEST(GroundFilter, ACanopyInTheNearSlicesIsNotTakenForGround) {
  testing::FieldSpec spec;
  spec.slope_x = spec.slope_y = 0.0;
  auto f = testing::make_field(spec);
  for (int i = 0; i < 3000; ++i) {  // a leaf layer over 1.8-2.3 m at 0.6 m
    const double x = 1.8 + 0.5 * (i % 50) / 50.0, y = -1.0 + 2.0 * (i / 50) / 60.0;
    testing::add(&f, x, y, -0.6, testing::kLeaf);
  }
  const auto r = filter_ground(f.cloud, GroundOptions{});
  const auto m = metrics(f, r);
  EXPECT_GT(m.precision, 0.9);
  EXPECT_GT(m.recall, 0.97);
  EXPECT_NEAR(r.plane_at(5.0).z_at(5.0, 0.0), -1.2, 0.03);
}

TEST(GroundFilter, EmptyCloudGivesNoGroundAndTheLevelPrior) {
  const auto r = filter_ground(Cloud{}, GroundOptions{});
  EXPECT_TRUE(r.ground.empty());
  EXPECT_NEAR(r.height(Eigen::Vector3d(3, 0, -1.2)), 0.0, 1e-12);
}

TEST(LevelRoi, DropsNonFiniteAndOutsidePointsAndRemovesTheTilt) {
  Cloud c;
  PointXYZIRT p{};
  p.x = 2.0f;  // 2 m along the sensor's x, which points 10 deg down
  c.push_back(p);
  p.x = std::numeric_limits<float>::quiet_NaN();
  c.push_back(p);
  p.x = -1.0f;  // behind
  c.push_back(p);
  p.x = -11.0f;  // behind, beyond roi_behind
  c.push_back(p);
  GroundOptions paper;  // the paper's ROI: 0-10 m ahead
  paper.x_behind = 0.0;
  std::vector<int> kept;
  std::size_t bad = 0;
  const Cloud out = level_roi(c, paper, &kept, &bad);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(kept, std::vector<int>{0});
  EXPECT_EQ(bad, 1u);
  EXPECT_NEAR(out[0].z, -2.0 * std::sin(10.0 * M_PI / 180.0), 1e-5);
  // The default ROI is the whole ring (roi_behind 10 m): the point 1 m behind stays.
  kept.clear();
  EXPECT_EQ(level_roi(c, GroundOptions{}, &kept, &bad).size(), 2u);
  EXPECT_EQ(kept, (std::vector<int>{0, 2}));
}

}  // namespace
}  // namespace agrimap::maize
