// Per-point colours of a cloud layer, computed once on the CPU as 8-bit RGB so that the
// budgeted subset (a prefix of the same arrays) costs no extra colour work.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/point_types.h"

namespace agrimap::render {

enum class ColorMode {
  kHeight,     // z [m] of the cloud's own frame through a perceptual colour map
  kIntensity,  // sensor intensity (unitless, sensor-specific scale) through a warm map
  kSolid,      // one colour for the whole layer
  kScanTime,   // the per-point `time` field [s] (sweep time; scan time in a map cloud)
  kSubmap,     // categorical colour of the `ring` field (the submap index in a map cloud)
  kRgb,        // the colour each point was recorded with (PointCloudFrame::rgb)
  kClass,      // the point's class (PointCloudFrame::labels; ASPRS colours for LAS codes)
  kField,      // a named per-point field (io/cloud/point_fields.h: returns, GPS time, plant_id)
};

// The values of a named per-point field, for kField: a ramp over the 2nd..98th percentile,
// or one colour per value for a categorical field (ids, counts, flags); NaN is "no data".
struct ScalarField {
  std::string name, unit;
  bool categorical = false;
  std::vector<float> values;  // one per point of the cloud
  double origin = 0.0;        // [unit] the values are relative to (GPS time's earliest point)
};

// One 8-bit sRGB colour per point, as PointCloudFrame::rgb holds them.
using PointColours = std::vector<std::array<std::uint8_t, 3>>;

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

// The 2nd..98th percentile of a per-point value: one stray point 50 m up must not squeeze
// the colour map of everything else into one colour.
struct ValueRange {
  float lo = 0.f, hi = 0.f;
};
ValueRange robust_range(const Cloud& cloud, ColorMode mode);
ValueRange robust_range(const std::vector<float>& values);

// A distinct colour for category `k` (a repeating 10-colour qualitative palette).
Rgb8 category_colour(std::size_t k);

// The colour of class `code`: the ASPRS LAS classes 0-18 as point-cloud tools draw them
// (ground brown, vegetation greens by height, building orange, water blue, noise magenta,
// ...), other codes from category_colour().
Rgb8 class_colour(std::uint8_t code);
// One class_colour() per label (PointCloudFrame::labels), for kClass.
PointColours class_colours(const std::vector<std::uint8_t>& labels);

// What a cloud can be coloured with besides its points: recorded colours (kRgb), class
// colours (kClass) and a named field (kField), each one entry per point of the cloud, or null.
struct ColourSources {
  const PointColours* rgb = nullptr;
  const PointColours* classes = nullptr;
  const ScalarField* field = nullptr;
};

// Colours for the points of `cloud` listed in `order` (one RGB triple per entry, in that
// order). kIntensity or kScanTime on a cloud whose values are all equal falls back to
// kHeight, as a flat colour would hide the geometry; so does kRgb, kClass or kField without
// its source. A field the user chose is drawn even when constant (the legend says so).
std::vector<std::uint8_t> cloud_colors(const Cloud& cloud, const std::vector<std::uint32_t>& order,
                                       ColorMode mode, Rgb8 solid, const ColourSources& from = {});
// The colour of a categorical field's value, and of "no data" (NaN).
Rgb8 field_category_colour(float value);

// The mode cloud_colors() really draws `mode` in, and the value range its ramp spans
// (empty for kSolid, kSubmap, kRgb, kClass and a categorical field): the fall-backs
// described above, shared with the colour legend so that the two never disagree.
struct ResolvedMode {
  ColorMode mode;
  ValueRange range;
};
ResolvedMode resolve_mode(const Cloud& cloud, ColorMode mode, const ColourSources& from = {});
// The colour of `t` in [0, 1] on the ramp of kHeight, kIntensity, kScanTime or kField.
Rgb8 ramp_colour(ColorMode mode, float t);
// The ASPRS name of LAS class `code` ("ground", "high vegetation"), nullptr above 18.
const char* asprs_class_name(std::uint8_t code);

// What a cloud is first shown in: its recorded colours, else intensity where the sensor
// really had it (on most scans it shows more structure than height), else height.
ColorMode default_color_mode(const PointCloudFrame& frame);

}  // namespace agrimap::render
