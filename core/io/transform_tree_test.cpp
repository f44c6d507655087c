#include "model/transform_tree.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap {
namespace {

StampedTransform make(double t, const std::string& parent, const std::string& child, double x,
                      double yaw) {
  StampedTransform s;
  s.stamp = t;
  s.parent = parent;
  s.child = child;
  s.T_parent_child.translate(Eigen::Vector3d(x, 0, 0));
  s.T_parent_child.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return s;
}

TEST(TransformTree, InterpolatesTranslationAndSlerpsRotation) {
  TransformTree tree;
  ASSERT_TRUE(tree.add(make(0.0, "odom", "base_link", 0.0, 0.0), false).ok());
  ASSERT_TRUE(tree.add(make(2.0, "odom", "base_link", 2.0, M_PI / 2), false).ok());
  auto T = tree.lookup("odom", "base_link", 1.0);
  ASSERT_TRUE(T.ok()) << T.error();
  EXPECT_NEAR(T->translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(T->rotation()).angle(), M_PI / 4, 1e-9);
}

TEST(TransformTree, ChainsThroughStaticEdgesAndInverts) {
  TransformTree tree;
  ASSERT_TRUE(tree.add(make(0.0, "odom", "base_link", 1.0, 0.0), false).ok());
  ASSERT_TRUE(tree.add(make(10.0, "odom", "base_link", 3.0, 0.0), false).ok());
  ASSERT_TRUE(tree.add(make(0.0, "base_link", "laser", 0.5, 0.0), true).ok());
  auto T = tree.lookup("odom", "laser", 5.0);
  ASSERT_TRUE(T.ok()) << T.error();
  EXPECT_NEAR(T->translation().x(), 2.5, 1e-12);
  auto inv = tree.lookup("laser", "odom", 5.0);
  ASSERT_TRUE(inv.ok());
  EXPECT_NEAR(inv->translation().x(), -2.5, 1e-12);
  EXPECT_EQ(tree.frames().size(), 3u);
}

TEST(TransformTree, ReportsGapsAndUnknownFrames) {
  TransformTree tree;
  ASSERT_TRUE(tree.add(make(0.0, "odom", "base_link", 0.0, 0.0), false).ok());
  ASSERT_TRUE(tree.add(make(1.0, "odom", "base_link", 1.0, 0.0), false).ok());
  EXPECT_FALSE(tree.lookup("odom", "base_link", 5.0).ok());
  EXPECT_TRUE(tree.lookup("odom", "base_link", 1.05, 0.1).ok());
  EXPECT_FALSE(tree.lookup("odom", "camera", 0.5).ok());
  EXPECT_FALSE(tree.add(make(0.0, "map", "base_link", 0.0, 0.0), false).ok());
  ASSERT_TRUE(tree.add(make(0.0, "map", "other", 0.0, 0.0), true).ok());
  EXPECT_FALSE(tree.lookup("odom", "other", 0.5).ok());  // two roots
}

}  // namespace
}  // namespace agrimap
