#include "eval/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::eval {
namespace {

TEST(Statistics, EmptyIsAllZero) {
  const Statistics s = compute_statistics({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.max, 0.0);
  EXPECT_EQ(s.rmse, 0.0);
}

TEST(Statistics, EvenCountHandComputed) {
  const Statistics s = compute_statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);                // average of the two middle values
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4));  // (1 + 4 + 9 + 16) / 4
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));       // population std, as numpy/evo
}

TEST(Statistics, OddCountAndSingleValue) {
  EXPECT_DOUBLE_EQ(compute_statistics({5.0, 1.0, 2.0}).median, 2.0);
  const Statistics one = compute_statistics({0.3});
  EXPECT_DOUBLE_EQ(one.mean, 0.3);
  EXPECT_DOUBLE_EQ(one.rmse, 0.3);
  EXPECT_DOUBLE_EQ(one.std, 0.0);
}

}  // namespace
}  // namespace agrimap::eval
