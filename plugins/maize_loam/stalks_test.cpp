// Stalk seeds and lines: DBSCAN on the kd-tree against a brute-force reference, the RANSAC
// line through a noisy stalk with leaf outliers, and the segmentation of a synthetic field.
#include "stalks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dbscan.h"
#include "test_field.h"

namespace agrimap::maize {
namespace {

TEST(Dbscan, KdTreeMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> n(0.0f, 0.03f);
  std::vector<Eigen::Vector3f> pts;
  for (int c = 0; c < 12; ++c) {
    const Eigen::Vector3f centre(3 * u(rng), 3 * u(rng), 0.1f * u(rng));
    for (int k = 0; k < 30; ++k) pts.push_back(centre + Eigen::Vector3f(n(rng), n(rng), n(rng)));
  }
  for (int k = 0; k < 300; ++k) pts.emplace_back(3 * u(rng), 3 * u(rng), 0.1f * u(rng));
  const float eps = 0.1f;
  const auto brute = dbscan(pts.size(), 5, [&](int i, std::vector<int>* out) {
    out->clear();
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if ((pts[j] - pts[i]).squaredNorm() < eps * eps) out->push_back(static_cast<int>(j));
    }
  });
  const auto tree = dbscan(pts, eps, 5);
  EXPECT_EQ(tree, brute);
  const int clusters = *std::max_element(tree.begin(), tree.end()) + 1;
  EXPECT_GE(clusters, 10);
  EXPECT_GT(std::count(tree.begin(), tree.end(), kNoise), 50);
}

TEST(Dbscan, SparsePointsAreNoise) {
  const std::vector<Eigen::Vector3f> pts{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(dbscan(pts, 0.1, 2), (std::vector<int>{kNoise, kNoise, kNoise}));
}

TEST(StalkLine, RansacRejectsLeafPoints) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.005);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d base(4.0, 0.3, -1.2);
  const Eigen::Vector3d dir = Eigen::Vector3d(std::sin(0.087), 0.0, std::cos(0.087));  // 5 deg
  Points pts;
  for (int k = 0; k < 60; ++k)
    pts.push_back(base + 0.8 * u(rng) * dir + Eigen::Vector3d(n(rng), n(rng), n(rng)));
  for (int k = 0; k < 40; ++k) {  // leaves: 5-30 cm out from the stalk, 0.3-0.7 m up
    const double a = 6.283 * u(rng), r = 0.05 + 0.25 * u(rng);
    pts.push_back(base + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.3 + 0.4 * u(rng)));
  }
  Line l;
  std::vector<int> in;
  ASSERT_TRUE(fit_line_ransac(pts, 0.02, 40, 0.35, 1, &l, &in));
  EXPECT_GT(l.dir.dot(dir), std::cos(1.0 * M_PI / 180.0));
  EXPECT_LT(l.distance(base), 0.005);
  EXPECT_GE(in.size(), 58u);
  EXPECT_LE(in.size(), 64u);
}

class Segmentation : public ::testing::TestWithParam<GrowMethod> {};

TEST_P(Segmentation, FindsThePlantedStalks) {
  const auto f = testing::make_field({});
  const auto g = filter_ground(f.cloud, GroundOptions{});
  StalkOptions o;  // the paper's seed slice and DBSCAN on this dense field
  o.seed_thickness = 0.05;
  o.min_points = 5;
  o.grow = GetParam();
  const auto r = find_stalks(f.cloud, g, o);
  int found = 0;
  for (const auto& s : f.stalks) {
    for (const auto& st : r.stalks) {
      if (std::hypot(st.line.point.x() - s.x(), st.line.point.y() - s.y()) < 0.03) {
        ++found;
        break;
      }
    }
  }
  EXPECT_GE(found, static_cast<int>(0.9 * f.stalks.size())) << r.stalks.size();
  EXPECT_LE(r.stalks.size(), f.stalks.size());
  std::size_t stalk_points = 0, leaf_points = 0;
  for (const auto& st : r.stalks) {
    for (int i : st.points)
      (f.kind[static_cast<std::size_t>(i)] == testing::kStalk ? stalk_points : leaf_points)++;
  }
  EXPECT_LT(leaf_points, stalk_points / 10);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Segmentation,
                         ::testing::Values(GrowMethod::kBox, GrowMethod::kMedianDirection));

TEST(PlantingLines, OffRowClustersAreRejected) {
  const std::vector<Eigen::Vector3f> c{
      {1, 0.3f, 0}, {2, 0.31f, 0}, {3, -0.29f, 0}, {4, 0.0f, 0}, {5, 0.9f, 0}};
  std::vector<bool> on;
  const PlantingLines lines = fit_planting_lines(c, 0.6, 0.1, 0.0, &on);
  EXPECT_LT(std::abs(std::remainder(lines.offset - 0.3, 0.6)), 0.02);  // 0.3 m + k 0.6 m
  EXPECT_EQ(lines.angle, 0.0);
  EXPECT_EQ(on, (std::vector<bool>{true, true, true, false, true}));
}

// 5 rows x 20 plants (2 cm jitter across) turned by `angle` in the level frame, and one
// cluster between the rows at 0.3 and 0.9 m, last.
std::vector<Eigen::Vector3f> turned_field(double angle) {
  std::vector<Eigen::Vector3f> c;
  auto put = [&](double along, double across) {
    c.emplace_back(static_cast<float>(along * std::cos(angle) - across * std::sin(angle)),
                   static_cast<float>(along * std::sin(angle) + across * std::cos(angle)), 0.0f);
  };
  for (int row = -2; row <= 2; ++row) {
    for (int k = 0; k < 20; ++k) put(0.5 + 0.25 * k, 0.3 + 0.6 * row + 0.02 * ((k % 3) - 1));
  }
  put(2.0, 0.6);
  return c;
}

// In a headland turn the rows run at an angle through the level frame: searching the
// direction keeps every plant on its row and still rejects the cluster between two rows.
TEST(PlantingLines, FindsTheRowDirectionInATurn) {
  for (const double deg : {0.0, 37.0, -80.0}) {
    const double a = deg * M_PI / 180.0;
    const auto c = turned_field(a);
    std::vector<bool> on;
    const PlantingLines lines = fit_planting_lines(c, 0.6, 0.1, M_PI / 2, &on);
    EXPECT_NEAR(lines.angle, a, 0.005) << deg << " deg";
    EXPECT_EQ(std::count(on.begin(), on.end(), true), 100) << deg << " deg";
    EXPECT_FALSE(on.back()) << deg << " deg";
  }
  // Along x only (the paper's check) most of a turned field is rejected.
  const auto c = turned_field(37.0 * M_PI / 180.0);
  std::vector<bool> on;
  fit_planting_lines(c, 0.6, 0.1, 0.0, &on);
  EXPECT_LT(std::count(on.begin(), on.end(), true), 60);
}

}  // namespace
}  // namespace agrimap::maize
