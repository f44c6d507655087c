#include "io/cloud/point_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agrimap::io {

std::vector<PointField> point_fields(const PointCloudFrame& frame) {
  std::vector<PointField> out;
  if (!frame.cloud) return out;
  const std::size_t n = frame.cloud->size();
  if (frame.instances.size() == n && n > 0) {
    out.push_back({"plant_id", "", true, PointField::Source::kInstance, {}});
  }
  const bool las = frame.has_records() && frame.records->format == "las";
  if (frame.labels.size() == n && n > 0 && !las) {
    out.push_back({"label", "", true, PointField::Source::kLabel, {}});
  }
  if (frame.has_records()) {
    for (LasRecordField& f : las_record_fields(*frame.records)) {
      out.push_back({f.name, f.unit, f.categorical, PointField::Source::kRecord, std::move(f)});
    }
  }
  return out;
}

double point_field_value(const PointCloudFrame& frame, const PointField& field, std::size_t i) {
  switch (field.source) {
    case PointField::Source::kInstance:
      return frame.instances.at(i);
    case PointField::Source::kLabel:
      return frame.labels.at(i);
    case PointField::Source::kRecord:
      if (!frame.has_records() || i >= frame.records->count()) break;
      return las_record_value(*frame.records, field.record, i);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::optional<FieldValues> point_field_values(const PointCloudFrame& frame,
                                              const std::string& name) {
  for (PointField& f : point_fields(frame)) {
    if (f.name != name) continue;
    const std::size_t n = frame.cloud->size();
    std::vector<double> raw(n);
    for (std::size_t i = 0; i < n; ++i) raw[i] = point_field_value(frame, f, i);
    FieldValues out{std::move(f), std::vector<float>(n), 0.0};
    if (out.field.record.kind == LasRecordField::Kind::kGpsTime) {
      double lo = std::numeric_limits<double>::infinity();
      for (double v : raw) {
        if (std::isfinite(v)) lo = std::min(lo, v);
      }
      if (std::isfinite(lo)) out.origin = lo;
    }
    for (std::size_t i = 0; i < n; ++i) out.values[i] = static_cast<float>(raw[i] - out.origin);
    return out;
  }
  return std::nullopt;
}

}  // namespace agrimap::io
