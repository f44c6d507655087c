// Per-point colours of a cloud layer, computed once on the CPU as 8-bit RGB so that the
// budgeted subset (a prefix of the same arrays) costs no extra colour work.
#pragma once

#include <cstdint>
#include <vector>

#include "model/point_types.h"

namespace agrimap::render {

enum class ColorMode {
  kHeight,     // z [m] of the cloud's own frame through a perceptual colour map
  kIntensity,  // sensor intensity (unitless, sensor-specific scale) through a warm map
  kSolid,      // one colour for the whole layer
};

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The 2nd..98th percentile of a per-point value: one stray point 50 m up must not squeeze
// the colour map of everything else into one colour.
struct ValueRange {
  float lo = 0.f, hi = 0.f;
};
ValueRange robust_range(const Cloud& cloud, bool intensity);

// Colours for the points of `cloud` listed in `order` (one RGB triple per entry, in that
// order). kIntensity on a cloud whose intensities are all equal falls back to kHeight, as a
// flat colour would hide the geometry.
std::vector<std::uint8_t> cloud_colors(const Cloud& cloud, const std::vector<std::uint32_t>& order,
                                       ColorMode mode, Rgb8 solid);

}  // namespace agrimap::render
