#include "greenhouse.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lidar.h"

namespace agrimap::agrisim {
namespace {

// A static sensor 0.75 m above the middle of the first aisle, looking at the rows.
SensorPoseFn aisle_pose() {
  return [](double) {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.translation() = Eigen::Vector3f(2.0f, -0.6f, 0.75f);
    return T;
  };
}

TEST(Greenhouse, LeafCountFollowsTheLeafAreaDensity) {
  GreenhouseConfig c;
  const Greenhouse full = build_greenhouse(c);
  // LAD * canopy volume / leaf area, over 3 rows (band volume excludes the 0.08 m gaps).
  const double canopy =
      3 * (c.row_length - 19 * c.row_gap) * c.canopy_width * (c.row_height - c.canopy_bottom);
  const double expected = c.lad * canopy / c.leaf_area;
  EXPECT_NEAR(static_cast<double>(full.leaves), expected, 0.01 * expected);
  c.lad = 2.945;
  const Greenhouse sparse = build_greenhouse(c);
  EXPECT_NEAR(static_cast<double>(sparse.leaves) / full.leaves, 2.945 / 5.301, 0.02);
}

TEST(Greenhouse, LowerLadGivesFewerCanopyHits) {
  LidarConfig lidar;
  lidar.range_noise = 0.0;
  std::size_t previous = SIZE_MAX;
  for (double lad : {5.301, 4.358, 3.416, 2.945}) {
    GreenhouseConfig c;
    c.lad = lad;
    const Greenhouse g = build_greenhouse(c);
    std::mt19937_64 rng(1);
    SweepStats st;
    sweep(g.scene, lidar, aisle_pose(), 0.0, rng, &st);
    EXPECT_LT(st.leaf_returns, previous) << "LAD " << lad;
    previous = st.leaf_returns;
    EXPECT_EQ(st.rays, 16u * 1800u);
  }
}

TEST(Greenhouse, LabelsAgreeWithGeometry) {
  const Greenhouse g = build_greenhouse(GreenhouseConfig{});
  LidarConfig lidar;
  lidar.range_noise = 0.0;
  std::mt19937_64 rng(1);
  std::vector<std::pair<Cls, std::uint32_t>> labels;
  const agrimap::Cloud cloud = sweep(g.scene, lidar, aisle_pose(), 0.0, rng, nullptr, &labels);
  ASSERT_EQ(labels.size(), cloud.size());
  std::size_t leaves = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap() + Eigen::Vector3f(2.0f, -0.6f, 0.75f);
    switch (labels[i].first) {
      case Cls::kGround:
        EXPECT_NEAR(p.z(), 0.f, 1e-3f);
        break;
      case Cls::kLeaf: {
        ++leaves;
        bool in_row = false;
        for (const auto& row : g.rows) {
          in_row = in_row || (std::abs(p.y() - row.y) <= row.half_width + 1e-3 &&
                              p.x() >= row.x_min - 1e-3 && p.x() <= row.x_max + 1e-3);
        }
        EXPECT_TRUE(in_row) << p.transpose();
        EXPECT_GE(p.z(), 0.3f - 0.04f);  // centre band minus a leaf radius
        EXPECT_LE(p.z(), 1.3f + 0.04f);
        break;
      }
      case Cls::kWall: {
        const bool on_wall = std::abs(p.x() - g.x_min) < 1e-3 || std::abs(p.x() - g.x_max) < 1e-3 ||
                             std::abs(p.y() - g.y_min) < 1e-3 || std::abs(p.y() - g.y_max) < 1e-3;
        EXPECT_TRUE(on_wall) << p.transpose();
        break;
      }
      default:
        break;
    }
  }
  EXPECT_GT(leaves, 1000u);
}

TEST(Greenhouse, SameSeedSameScanDifferentSeedDifferentScan) {
  const Greenhouse a = build_greenhouse(GreenhouseConfig{});
  LidarConfig lidar;
  std::mt19937_64 r1(5), r2(5), r3(6);
  const auto s1 = sweep(a.scene, lidar, aisle_pose(), 0.0, r1);
  const auto s2 = sweep(a.scene, lidar, aisle_pose(), 0.0, r2);
  const auto s3 = sweep(a.scene, lidar, aisle_pose(), 0.0, r3);
  ASSERT_EQ(s1.size(), s2.size());
  bool same = true, differs = false;
  for (std::size_t i = 0; i < s1.size(); ++i) {
    same = same && s1[i].x == s2[i].x && s1[i].y == s2[i].y && s1[i].z == s2[i].z;
    differs = differs || i >= s3.size() || s1[i].x != s3[i].x;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace agrimap::agrisim
