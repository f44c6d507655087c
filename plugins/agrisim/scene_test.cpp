#include "scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::agrisim {
namespace {

TEST(Scene, BoxHitsMatchTheAnalyticDistance) {
  Scene s;
  s.add_box({2, -1, -1}, {3, 1, 1}, Cls::kWall, 7);
  s.commit();
  auto h = s.cast({0, 0, 0}, {1, 0, 0}, 0.f, 100.f);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.0f, 1e-5f);
  EXPECT_EQ(h->cls, Cls::kWall);
  EXPECT_EQ(h->id, 7u);
  EXPECT_NEAR(h->normal.x(), -1.f, 1e-5f);
  // A slanted ray: the face x = 2 at distance 2 / cos(20 deg), at y = 0.73.
  const float a = 20.f * static_cast<float>(M_PI) / 180.f;
  h = s.cast({0, 0, 0}, {std::cos(a), std::sin(a), 0}, 0.f, 100.f);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.f / std::cos(a), 1e-4f);
  EXPECT_FALSE(s.cast({0, 0, 0}, {-1, 0, 0}, 0.f, 100.f));
  EXPECT_FALSE(s.cast({0, 0, 0}, {1, 0, 0}, 0.f, 1.5f));  // beyond t_max
}

TEST(Scene, CylinderHitsMatchTheAnalyticDistance) {
  Scene s;
  s.add_cylinder(5, 0.3f, 0.5f, 0, 2, Cls::kTrunk, 3);
  s.commit();
  auto h = s.cast({0, 0, 1}, {1, 0, 0}, 0.f, 100.f);
  ASSERT_TRUE(h);
  // x where (x - 5)^2 + 0.3^2 = 0.5^2 on the near side: 5 - 0.4
  EXPECT_NEAR(h->t, 4.6f, 1e-3f);
  EXPECT_EQ(h->cls, Cls::kTrunk);
  EXPECT_FALSE(s.cast({0, 0, 1}, {0, 1, 0}, 0.f, 100.f));
}

TEST(Scene, DiscHitsInsideTheRadiusOnly) {
  Scene s;
  s.add_disc({0, 0, 3}, {0, 0, 1}, 0.026f, Cls::kLeaf, 11);  // a 21.2 cm^2 leaf
  s.commit();
  auto h = s.cast({0.02f, 0, 0}, {0, 0, 1}, 0.f, 100.f);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 3.f, 1e-4f);
  EXPECT_EQ(h->id, 11u);
  EXPECT_FALSE(s.cast({0.03f, 0, 0}, {0, 0, 1}, 0.f, 100.f));
}

TEST(Scene, NearestOfSeveralObjectsWins) {
  Scene s;
  s.add_box({10, -5, -5}, {11, 5, 5}, Cls::kWall, 1);
  s.add_cylinder(4, 0, 0.1f, -1, 1, Cls::kRod, 2);
  s.add_disc({2, 0, 0}, {1, 0, 0}, 0.05f, Cls::kLeaf, 3);
  s.commit();
  EXPECT_EQ(s.cast({0, 0, 0}, {1, 0, 0}, 0.f, 100.f)->cls, Cls::kLeaf);
  EXPECT_EQ(s.cast({0, 0, 0.5f}, {1, 0, 0}, 0.f, 100.f)->cls, Cls::kRod);
  EXPECT_EQ(s.cast({0, 0, 2}, {1, 0, 0}, 0.f, 100.f)->cls, Cls::kWall);
}

}  // namespace
}  // namespace agrimap::agrisim
