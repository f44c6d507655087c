#include "io/las/las_fields.h"

#include <cstdint>
#include <cstring>

#include "io/las/las_reader.h"

namespace agrimap::io {
namespace {

using Kind = LasRecordField::Kind;

template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // LAS is little-endian, as are the targets we build for
  return v;
}

bool has_gps_time(int format) { return format == 1 || format >= 3; }

}  // namespace

std::vector<LasRecordField> las_record_fields(const PointRecords& records) {
  std::vector<LasRecordField> out;
  const int f = records.layout;
  if (records.format != "las" || f < 0 || f > 10) return out;
  const bool extended = f >= 6;
  auto add = [&out](const char* name, Kind kind, bool categorical, const char* unit = "") {
    out.push_back({name, unit, categorical, kind, {}});
  };
  add("return_number", Kind::kReturnNumber, true);
  add("number_of_returns", Kind::kNumberOfReturns, true);
  add("scan_angle", Kind::kScanAngle, false, "deg");
  add("user_data", Kind::kUserData, false);
  add("point_source_id", Kind::kPointSourceId, true);
  if (has_gps_time(f)) add("gps_time", Kind::kGpsTime, false, "s");
  if (extended) add("scanner_channel", Kind::kScannerChannel, true);
  add("synthetic", Kind::kSynthetic, true);
  add("key_point", Kind::kKeyPoint, true);
  add("withheld", Kind::kWithheld, true);
  if (extended) add("overlap", Kind::kOverlap, true);
  if (f == 8 || f == 10) add("nir", Kind::kNir, false);
  std::vector<std::string> ignored;
  for (const LasExtraField& e :
       las_extra_fields(las_record_vlrs(records), las_format_size(f), records.stride, &ignored)) {
    if (e.data_type == 0) continue;  // opaque bytes have no value to colour by
    out.push_back({e.name, "", false, Kind::kExtra, e});
  }
  return out;
}

double las_record_value(const PointRecords& records, const LasRecordField& field, std::size_t i) {
  const std::uint8_t* p = records.record(i);
  const bool extended = records.layout >= 6;
  switch (field.kind) {
    case Kind::kReturnNumber:
      return extended ? p[14] & 0x0F : p[14] & 0x07;
    case Kind::kNumberOfReturns:
      return extended ? p[14] >> 4 : (p[14] >> 3) & 0x07;
    case Kind::kScanAngle:
      return extended ? get<std::int16_t>(p + 18) * 0.006 : static_cast<std::int8_t>(p[16]);
    case Kind::kUserData:
      return p[17];
    case Kind::kPointSourceId:
      return get<std::uint16_t>(p + (extended ? 20 : 18));
    case Kind::kGpsTime:
      return get<double>(p + (extended ? 22 : 20));
    case Kind::kScannerChannel:
      return (p[15] >> 4) & 0x03;
    case Kind::kSynthetic:
      return extended ? p[15] & 0x01 : (p[15] >> 5) & 0x01;
    case Kind::kKeyPoint:
      return extended ? (p[15] >> 1) & 0x01 : (p[15] >> 6) & 0x01;
    case Kind::kWithheld:
      return extended ? (p[15] >> 2) & 0x01 : (p[15] >> 7) & 0x01;
    case Kind::kOverlap:
      return (p[15] >> 3) & 0x01;
    case Kind::kNir:
      return get<std::uint16_t>(p + 36);
    case Kind::kExtra:
      return las_extra_value(field.extra, reinterpret_cast<const char*>(p));
  }
  return 0.0;
}

}  // namespace agrimap::io
