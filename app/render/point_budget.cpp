#include "render/point_budget.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace agrimap::render {

std::vector<std::size_t> allocate_budget(const std::vector<std::size_t>& counts,
                                         std::size_t budget) {
  const std::size_t total = std::accumulate(counts.begin(), counts.end(), std::size_t{0});
  if (total <= budget) return counts;
  std::vector<std::size_t> out(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    // long double keeps the product exact enough for 1e9 points x 1e9 budget; floor keeps
    // the sum at or under the budget.
    const long double share = static_cast<long double>(counts[i]) * budget / total;
    out[i] = std::min(counts[i], static_cast<std::size_t>(share));
  }
  return out;
}

std::vector<std::uint32_t> shuffled_order(std::size_t n, std::uint32_t seed) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::mt19937 rng(seed);
  // Fisher-Yates with our own index draw: std::shuffle's sequence differs between standard
  // libraries, and screenshots in the docs should not.
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

}  // namespace agrimap::render
