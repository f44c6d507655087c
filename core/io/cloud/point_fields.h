// The per-point scalar fields of a frame beyond x y z, intensity, ring and time: its plant
// ids and labels, and the fields of the source's records (LAS returns, GPS time, extra bytes
// ...; io/las/las_fields.h). One list for the viewer's "Colour by" and its picked-point
// attributes, so that what can be coloured is what a pick shows.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/las/las_fields.h"
#include "model/cloud.h"

namespace agrimap::io {

struct PointField {
  enum class Source { kLabel, kInstance, kRecord };
  std::string name;  // "plant_id", "label", "return_number", an extra-bytes name ...
  std::string unit;  // "deg", "s" or empty
  bool categorical = false;
  Source source = Source::kRecord;
  LasRecordField record;  // for kRecord
};

// The fields `frame` has for every point of its cloud, in a stable order: plant_id, label
// (not for LAS, whose labels are its classification, drawn by class), then the records'.
std::vector<PointField> point_fields(const PointCloudFrame& frame);

// The value of `field` at point `i` (NaN where the source stores no data).
double point_field_value(const PointCloudFrame& frame, const PointField& field, std::size_t i);

// All values of the field named `name`, as floats for drawing: GPS time as seconds since the
// earliest point (float cannot hold 3e8 s to the millisecond), with that origin in `origin`.
struct FieldValues {
  PointField field;
  std::vector<float> values;  // one per point of frame.cloud
  double origin = 0.0;        // subtracted from every value
};
std::optional<FieldValues> point_field_values(const PointCloudFrame& frame,
                                              const std::string& name);

}  // namespace agrimap::io
