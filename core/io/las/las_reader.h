// ASPRS LAS 1.0-1.4 point clouds, point formats 0-10. Hand-written: Debian's PDAL and liblas
// would pull GDAL/GEOS/Boost stacks into the core library for one flat binary format, and
// neither exposes the raw record fields (flags, returns) this reader keeps. LAZ is refused.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/las/las_vlr.h"
#include "model/cloud.h"
#include "model/expected.h"

namespace agrimap::io {

struct LasHeader {
  int version_major = 1, version_minor = 0;
  int point_format = 0;             // 0-10
  std::uint16_t record_length = 0;  // [bytes], may exceed the format's size (extra bytes)
  std::uint32_t point_offset = 0;   // [bytes] from the file start to the first point
  std::uint32_t vlr_count = 0;
  std::uint64_t point_count = 0;  // the 64-bit count from LAS 1.4 when set
  Eigen::Vector3d scale = Eigen::Vector3d::Ones(), offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // CRS units
  std::string system_id, software;
  std::vector<LasVlr> vlrs;   // VLRs, and the LAS 1.4 EVLRs of LASF_Projection / LASF_Spec
  std::optional<LasCrs> crs;  // from the GeoTIFF-key or WKT VLRs; nullopt when absent/unusable
  std::vector<LasExtraField> extra_fields;  // declared by the extra-bytes VLR
  std::vector<std::string> warnings;        // unusable CRS keys, bad VLRs ... (no file name)
  std::string kept_evlrs;  // the LAS 1.4 EVLRs kept in `vlrs`, as stored (60-byte header + data)
  bool has_gps_time() const { return point_format == 1 || point_format >= 3; }
  bool has_rgb() const;
};

// Every attribute of the points; arrays are empty when the point format lacks them.
struct LasData {
  LasHeader header;
  // Subtracted from every coordinate so float32 keeps mm precision with large CRS values:
  // the min corner of the stored points (the header's bounds may be stale or 0), in CRS
  // units; the header's min corner for a file without points. Also frame.georef.origin.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // (x y z - origin) converted to metres when the CRS has a linear unit other than the metre
  // (frame.georef.metres_per_unit; z in the vertical CS's unit, else the horizontal one),
  // intensity, time = GPS time - earliest GPS time [s]; rgb as 8-bit colours (see rgb_8bit);
  // labels = classification; georef (CRS, origin, units, scale/offset) and records (every
  // point record as stored) for write_las(PointCloudFrame).
  PointCloudFrame frame;
  std::vector<std::uint8_t> classification;  // ASPRS class (2 ground, 6 building ...)
  std::vector<std::uint8_t> return_number;   // 1-based
  std::vector<std::uint8_t> number_of_returns;
  std::vector<std::array<std::uint16_t, 3>> rgb;  // as stored
  // True when no colour channel of any point exceeds 255: the writer put 8-bit values in the
  // 16-bit fields (frame.rgb = rgb); otherwise frame.rgb = rgb >> 8.
  bool rgb_8bit = false;
  std::vector<double> gps_time;  // [s] as stored (GPS week or adjusted standard time)
  // One array per header.extra_fields entry: scaled values, NaN for no-data / opaque bytes.
  std::vector<std::vector<double>> extra;
};

// The header, VLRs, CRS and extra-bytes layout; errors name the file (not LAS, LAZ, damaged
// header). VLRs that run past their space, or an unusable CRS, are warnings, not errors.
Expected<LasHeader> read_las_header(const std::string& path);
// Header and points. A LAZ file (compressed bit in the format id, or .laz) is refused with a
// message that says how to convert it. A file shorter than its header promises is an error.
Expected<LasData> read_las(const std::string& path);
// The points of `path` laid out as `header` (read_las_header of the same file) says, without
// reading the header, VLRs and CRS again; out.header is a copy of `header`.
Expected<LasData> read_las(const std::string& path, const LasHeader& header);

// [bytes] read_las allocates for the file's points; read_las refuses a file whose points need
// more than the memory available (io/memory_budget.h), before it allocates.
std::uint64_t las_memory_needed(const LasHeader& header);

// [bytes] of a point record of format 0-10 without extra bytes; 0 for other formats.
std::size_t las_format_size(int format);

// The VLRs (and kept EVLRs) of the file `records` were read from, parsed again from the
// header and trailer they carry (empty for records of another format): what a viewer needs to
// name their extra bytes after a step subset them.
std::vector<LasVlr> las_record_vlrs(const PointRecords& records);

// Metres per CRS unit of x y z (1 1 1 without a CRS or with a geographic one): what the
// reader multiplies (coordinate - origin) by.
Eigen::Vector3d las_metres_per_unit(const LasHeader& header);
// The float coordinate of axis k the reader makes of a stored integer: what a writer compares
// a point with to tell whether a step moved it.
float las_local(std::int32_t stored, int k, const LasHeader& header, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& metres_per_unit);

}  // namespace agrimap::io
