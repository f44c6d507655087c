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
  kScanTime,   // the per-point `time` field [s] (sweep time; scan time in a map cloud)
  kSubmap,     // categorical colour of the `ring` field (the submap index in a map cloud)
};

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The 2nd..98th percentile of a per-point value: one stray point 50 m up must not squeeze
// the colour map of everything else into one colour.
struct ValueRange {
  float lo = 0.f, hi = 0.f;
};
ValueRange robust_range(const Cloud& cloud, ColorMode mode);

// A distinct colour for category `k` (a repeating 10-colour qualitative palette).
Rgb8 category_colour(std::size_t k);

// Colours for the points of `cloud` listed in `order` (one RGB triple per entry, in that
// order). kIntensity or kScanTime on a cloud whose values are all equal falls back to
// kHeight, as a flat colour would hide the geometry.
std::vector<std::uint8_t> cloud_colors(const Cloud& cloud, const std::vector<std::uint32_t>& order,
                                       ColorMode mode, Rgb8 solid);

}  // namespace agrimap::render
