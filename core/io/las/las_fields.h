// The named per-point fields of LAS point records that agrimap's point type does not model
// (returns, scan angle, user data, point source id, GPS time, flags, NIR, extra bytes),
// decoded from the records a frame keeps (PointRecords, model/cloud_georef.h) by the
// ASPRS LAS 1.4 R15 record layouts: legacy formats 0-5 and extended formats 6-10 differ in
// bit widths and offsets. What a viewer colours by, and what a picked point shows.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/las/las_vlr.h"
#include "model/cloud_georef.h"

namespace agrimap::io {

struct LasRecordField {
  enum class Kind {
    kReturnNumber,
    kNumberOfReturns,
    kScanAngle,  // [deg]: int8 whole degrees (0-5), int16 in 0.006 deg (6-10)
    kUserData,
    kPointSourceId,
    kGpsTime,  // [s] as stored
    kScannerChannel,
    kSynthetic,
    kKeyPoint,
    kWithheld,
    kOverlap,
    kNir,
    kExtra,  // an extra-bytes field, decoded by `extra`
  };
  std::string name;          // "return_number", "gps_time", or the extra-bytes field's name
  std::string unit;          // "deg", "s", or empty
  bool categorical = false;  // ids, counts and flags: one colour per value, not a ramp
  Kind kind = Kind::kExtra;
  LasExtraField extra;  // for kExtra
  // A one-bit flag (synthetic, key-point, withheld, overlap).
  bool flag() const { return kind >= Kind::kSynthetic && kind <= Kind::kOverlap; }
};

// The fields the records' point format has, in R15 order, then their extra bytes (opaque
// ones left out); empty for records that are not LAS.
std::vector<LasRecordField> las_record_fields(const PointRecords& records);

// The value of `field` in record `i` (NaN for an extra-bytes no-data value).
double las_record_value(const PointRecords& records, const LasRecordField& field, std::size_t i);

}  // namespace agrimap::io
