#include "render/point_budget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace agrimap::render {
namespace {

TEST(AllocateBudget, EverythingFitsKeepsFullCounts) {
  EXPECT_EQ(allocate_budget({100, 200}, 1000), (std::vector<std::size_t>{100, 200}));
}

TEST(AllocateBudget, SplitsInProportionAndStaysUnderBudget) {
  const std::vector<std::size_t> counts{167198, 50000, 1};
  const auto out = allocate_budget(counts, 100000);
  EXPECT_LE(std::accumulate(out.begin(), out.end(), std::size_t{0}), 100000u);
  EXPECT_NEAR(static_cast<double>(out[0]) / out[1], 167198.0 / 50000.0, 0.01);
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_LE(out[i], counts[i]);
}

TEST(AllocateBudget, ZeroBudgetDrawsNothing) {
  EXPECT_EQ(allocate_budget({10, 20}, 0), (std::vector<std::size_t>{0, 0}));
}

TEST(ShuffledOrder, IsAPermutationAndDeterministic) {
  auto a = shuffled_order(1000);
  EXPECT_EQ(a, shuffled_order(1000));
  EXPECT_NE(a, shuffled_order(1000, 7));
  std::sort(a.begin(), a.end());
  for (std::uint32_t i = 0; i < 1000; ++i) EXPECT_EQ(a[i], i);
}

}  // namespace
}  // namespace agrimap::render
