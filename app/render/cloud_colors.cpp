#include "render/cloud_colors.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace agrimap::render {
namespace {

// Control points of two colour maps (sRGB 0..255), evenly spaced over [0, 1]. Height uses a
// viridis-like ramp (dark blue ground to yellow canopy), intensity an inferno-like one, so
// the two modes are not confused on screen.
constexpr std::array<Rgb8, 6> kHeightStops{
    {{68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81}, {253, 231, 37}}};
constexpr std::array<Rgb8, 6> kIntensityStops{
    {{40, 11, 84}, {101, 21, 110}, {159, 42, 99}, {212, 72, 66}, {245, 125, 21}, {250, 193, 39}}};

template <std::size_t N>
Rgb8 lookup(const std::array<Rgb8, N>& stops, float t) {
  if (!(t >= 0.f)) t = 0.f;  // also catches NaN, which std::clamp would pass through
  t = std::min(t, 1.f) * static_cast<float>(N - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), N - 2);
  const float f = t - static_cast<float>(i);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g),
          mix(stops[i].b, stops[i + 1].b)};
}

float value_of(const PointXYZIRT& p, bool intensity) { return intensity ? p.intensity : p.z; }

}  // namespace

ValueRange robust_range(const Cloud& cloud, bool intensity) {
  // A strided sample of at most ~64k values is plenty for percentiles and keeps this linear.
  const std::size_t n = cloud.size();
  if (n == 0) return {};
  const std::size_t stride = std::max<std::size_t>(1, n / 65536);
  std::vector<float> v;
  v.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) {
    const float x = value_of(cloud[i], intensity);
    if (std::isfinite(x)) v.push_back(x);
  }
  if (v.empty()) return {};
  auto at = [&v](double q) {
    auto it = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), it, v.end());
    return *it;
  };
  return {at(0.02), at(0.98)};
}

std::vector<std::uint8_t> cloud_colors(const Cloud& cloud, const std::vector<std::uint32_t>& order,
                                       ColorMode mode, Rgb8 solid) {
  std::vector<std::uint8_t> rgb(order.size() * 3);
  ValueRange range;
  bool intensity = mode == ColorMode::kIntensity;
  if (mode != ColorMode::kSolid) {
    range = robust_range(cloud, intensity);
    if (intensity && !(range.hi > range.lo)) {
      intensity = false;
      range = robust_range(cloud, false);
    }
  }
  const float span = range.hi > range.lo ? range.hi - range.lo : 1.f;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Rgb8 c = solid;
    if (mode != ColorMode::kSolid) {
      const float t = (value_of(cloud[order[k]], intensity) - range.lo) / span;
      c = intensity ? lookup(kIntensityStops, t) : lookup(kHeightStops, t);
    }
    rgb[3 * k] = c.r;
    rgb[3 * k + 1] = c.g;
    rgb[3 * k + 2] = c.b;
  }
  return rgb;
}

}  // namespace agrimap::render
