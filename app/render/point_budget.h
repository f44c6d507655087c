// How many points each cloud layer may draw while the camera moves. Software GL (llvmpipe)
// draws ~1M points in ~300 ms, so interactive frames draw a shuffled subset of every layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace agrimap::render {

// Splits `budget` points over layers of `counts` points in proportion to their size. The
// result never exceeds a layer's count and its sum never exceeds `budget`; when everything
// fits, every layer gets its full count.
std::vector<std::size_t> allocate_budget(const std::vector<std::size_t>& counts,
                                         std::size_t budget);

// A permutation of 0..n-1 (fixed seed, so views are reproducible): any prefix of it is an
// unbiased random subset, which avoids the stripes a plain stride leaves on scan-ordered
// (ring by ring) clouds.
std::vector<std::uint32_t> shuffled_order(std::size_t n, std::uint32_t seed = 0x5eed);

}  // namespace agrimap::render
