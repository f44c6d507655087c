#include "render/cloud_colors.h"

#include <QCoreApplication>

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

// Fields use a turbo-like rainbow, as CloudCompare's scalar fields do: the most values told
// apart for attributes with no natural direction (return number, scan angle, GPS time).
constexpr std::array<Rgb8, 7> kFieldStops{{{48, 18, 59},
                                           {70, 134, 251},
                                           {27, 229, 181},
                                           {164, 252, 60},
                                           {251, 185, 56},
                                           {227, 72, 12},
                                           {122, 4, 3}}};
constexpr Rgb8 kNoData{90, 90, 90};

// Time uses a cool-to-warm ramp: early scans blue, late ones red.
constexpr std::array<Rgb8, 5> kTimeStops{
    {{59, 76, 192}, {124, 159, 249}, {221, 221, 221}, {244, 154, 123}, {180, 4, 38}}};
// Tableau-10-like qualitative palette, bright enough on the dark background.
constexpr std::array<Rgb8, 10> kCategories{{{31, 119, 180},
                                            {255, 127, 14},
                                            {44, 160, 44},
                                            {214, 39, 40},
                                            {148, 103, 189},
                                            {140, 86, 75},
                                            {227, 119, 194},
                                            {188, 189, 34},
                                            {23, 190, 207},
                                            {230, 230, 230}}};

float value_of(const PointXYZIRT& p, ColorMode mode) {
  switch (mode) {
    case ColorMode::kIntensity:
      return p.intensity;
    case ColorMode::kScanTime:
      return p.time;
    default:
      return p.z;
  }
}

}  // namespace

Rgb8 category_colour(std::size_t k) { return kCategories[k % kCategories.size()]; }

Rgb8 class_colour(std::uint8_t code) {
  // ASPRS LAS 1.4 R15 Table 17, in the colours CloudCompare, QGIS and PDAL users know.
  static constexpr std::array<Rgb8, 19> kAsprs{{{150, 150, 150},  // 0 created, never classified
                                                {200, 200, 200},  // 1 unclassified
                                                {170, 110, 40},   // 2 ground
                                                {140, 210, 90},   // 3 low vegetation
                                                {60, 170, 60},    // 4 medium vegetation
                                                {20, 110, 30},    // 5 high vegetation
                                                {230, 120, 40},   // 6 building
                                                {255, 60, 200},   // 7 low point (noise)
                                                {255, 230, 120},  // 8 reserved (model key)
                                                {60, 120, 230},   // 9 water
                                                {120, 80, 60},    // 10 rail
                                                {90, 90, 100},    // 11 road surface
                                                {255, 255, 255},  // 12 reserved (overlap)
                                                {250, 250, 60},   // 13 wire guard
                                                {250, 200, 60},   // 14 wire conductor
                                                {200, 60, 60},    // 15 transmission tower
                                                {250, 150, 150},  // 16 wire connector
                                                {150, 120, 200},  // 17 bridge deck
                                                {255, 0, 255}}};  // 18 high noise
  return code < kAsprs.size() ? kAsprs[code] : category_colour(code);
}

PointColours class_colours(const std::vector<std::uint8_t>& labels) {
  PointColours out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const Rgb8 c = class_colour(labels[i]);
    out[i] = {c.r, c.g, c.b};
  }
  return out;
}

namespace {

// A strided sample of at most ~64k finite values is plenty for percentiles and keeps this
// linear.
template <class ValueAt>
ValueRange percentile_range(std::size_t n, ValueAt value_at) {
  if (n == 0) return {};
  const std::size_t stride = std::max<std::size_t>(1, n / 65536);
  std::vector<float> v;
  v.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) {
    const float x = value_at(i);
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

}  // namespace

ValueRange robust_range(const Cloud& cloud, ColorMode mode) {
  return percentile_range(cloud.size(), [&](std::size_t i) { return value_of(cloud[i], mode); });
}

ValueRange robust_range(const std::vector<float>& values) {
  return percentile_range(values.size(), [&](std::size_t i) { return values[i]; });
}

Rgb8 field_category_colour(float value) {
  if (!std::isfinite(value)) return kNoData;
  const long long k = std::llround(value);
  return category_colour(static_cast<std::size_t>(((k % 10) + 10) % 10));
}

Rgb8 ramp_colour(ColorMode mode, float t) {
  return mode == ColorMode::kIntensity  ? lookup(kIntensityStops, t)
         : mode == ColorMode::kScanTime ? lookup(kTimeStops, t)
         : mode == ColorMode::kField    ? lookup(kFieldStops, t)
                                        : lookup(kHeightStops, t);
}

ResolvedMode resolve_mode(const Cloud& cloud, ColorMode mode, const ColourSources& from) {
  const PointColours* colours = mode == ColorMode::kRgb     ? from.rgb
                                : mode == ColorMode::kClass ? from.classes
                                                            : nullptr;
  if (mode == ColorMode::kRgb || mode == ColorMode::kClass) {
    if (colours && colours->size() == cloud.size()) return {mode, {}};
    mode = ColorMode::kHeight;
  }
  if (mode == ColorMode::kField) {
    const ScalarField* f = from.field;
    if (f && f->values.size() == cloud.size()) {
      return {mode, f->categorical ? ValueRange{} : robust_range(f->values)};
    }
    mode = ColorMode::kHeight;
  }
  if (mode == ColorMode::kSolid || mode == ColorMode::kSubmap) return {mode, {}};
  ValueRange range = robust_range(cloud, mode);
  if (mode != ColorMode::kHeight && !(range.hi > range.lo)) {
    mode = ColorMode::kHeight;
    range = robust_range(cloud, mode);
  }
  return {mode, range};
}

const char* asprs_class_name(std::uint8_t code) {
  // Source strings for the legend (translated there, context agrimap::render::VtkView).
  static constexpr std::array<const char*, 19> kNames{{
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "never classified"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "unclassified"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "ground"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "low vegetation"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "medium vegetation"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "high vegetation"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "building"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "low point"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "reserved"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "water"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "rail"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "road surface"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "overlap"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "wire guard"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "wire conductor"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "transmission tower"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "wire connector"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "bridge deck"),
      QT_TRANSLATE_NOOP("agrimap::render::VtkView", "high noise"),
  }};
  return code < kNames.size() ? kNames[code] : nullptr;
}

ColorMode default_color_mode(const PointCloudFrame& frame) {
  if (frame.has_rgb()) return ColorMode::kRgb;
  return frame.has_field("intensity") ? ColorMode::kIntensity : ColorMode::kHeight;
}

std::vector<std::uint8_t> cloud_colors(const Cloud& cloud, const std::vector<std::uint32_t>& order,
                                       ColorMode mode, Rgb8 solid, const ColourSources& from) {
  std::vector<std::uint8_t> rgb(order.size() * 3);
  const ResolvedMode resolved = resolve_mode(cloud, mode, from);
  mode = resolved.mode;
  if (mode == ColorMode::kRgb || mode == ColorMode::kClass) {
    const PointColours& colours = mode == ColorMode::kRgb ? *from.rgb : *from.classes;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& c = colours[order[k]];
      std::copy(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * k));
    }
    return rgb;
  }
  const ValueRange range = resolved.range;
  if (mode == ColorMode::kField) {
    const ScalarField& f = *from.field;
    const float span = range.hi > range.lo ? range.hi - range.lo : 1.f;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const float v = f.values[order[k]];
      const Rgb8 c = !std::isfinite(v)     ? kNoData
                     : f.categorical       ? field_category_colour(v)
                     : range.hi > range.lo ? ramp_colour(mode, (v - range.lo) / span)
                                           : ramp_colour(mode, 0.5f);
      rgb[3 * k] = c.r;
      rgb[3 * k + 1] = c.g;
      rgb[3 * k + 2] = c.b;
    }
    return rgb;
  }
  const bool ramp = mode != ColorMode::kSolid && mode != ColorMode::kSubmap;
  const float span = range.hi > range.lo ? range.hi - range.lo : 1.f;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Rgb8 c = solid;
    const PointXYZIRT& p = cloud[order[k]];
    if (mode == ColorMode::kSubmap) {
      c = category_colour(p.ring);
    } else if (ramp) {
      c = ramp_colour(mode, (value_of(p, mode) - range.lo) / span);
    }
    rgb[3 * k] = c.r;
    rgb[3 * k + 1] = c.g;
    rgb[3 * k + 2] = c.b;
  }
  return rgb;
}

}  // namespace agrimap::render
