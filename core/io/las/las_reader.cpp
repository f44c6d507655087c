#include "io/las/las_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/memory_budget.h"

namespace agrimap::io {
namespace {

// Sizes of the point formats 0-10 without extra bytes [bytes].
constexpr std::uint16_t kFormatSize[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

template <class T>
T get(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // LAS is little-endian, as are the targets we build for
  return v;
}

std::string text(const char* p, std::size_t n) {
  std::string s(p, strnlen(p, n));
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string laz_message(const std::string& path) {
  return path + ": LAZ (compressed LAS) is not supported; convert it to LAS first, e.g. " +
         "`pdal translate " + path + " out.las` or `las2las -i " + path + " -o out.las`";
}

bool is_laz_name(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".laz";
}

// VLRs sit between the header and the points; a VLR that runs past them ends the list.
void read_vlrs(std::istream& in, std::uint16_t header_size, LasHeader* hd) {
  in.clear();
  in.seekg(header_size);
  std::uint64_t at = header_size;
  for (std::uint32_t i = 0; i < hd->vlr_count; ++i) {
    char v[54];
    if (at + 54 > hd->point_offset || !in.read(v, 54)) {
      hd->warnings.push_back("VLR " + std::to_string(i) + " of " + std::to_string(hd->vlr_count) +
                             " runs into the point data; the " + "remaining VLRs are ignored");
      return;
    }
    LasVlr vlr{text(v + 2, 16), get<std::uint16_t>(v + 18), text(v + 22, 32), {}};
    const auto length = get<std::uint16_t>(v + 20);
    vlr.data.resize(length);
    if (at + 54 + length > hd->point_offset ||
        !in.read(vlr.data.data(), static_cast<std::streamsize>(length))) {
      hd->warnings.push_back("VLR " + std::to_string(i) + " (" + vlr.user_id + " " +
                             std::to_string(vlr.record_id) + ") runs into the point data; " +
                             "it and the remaining VLRs are ignored");
      return;
    }
    at += 54 + length;
    hd->vlrs.push_back(std::move(vlr));
  }
}

// LAS 1.4 extended VLRs after the points; only the CRS and extra-bytes ones are kept.
void read_evlrs(std::istream& in, std::uint64_t start, std::uint32_t count, std::uint64_t file_size,
                LasHeader* hd) {
  in.clear();
  std::uint64_t at = start;
  for (std::uint32_t i = 0; i < count; ++i) {
    char v[60];
    in.seekg(static_cast<std::streamoff>(at));
    if (at + 60 > file_size || !in.read(v, 60)) {
      hd->warnings.push_back("EVLR " + std::to_string(i) + " lies beyond the end of the file");
      return;
    }
    LasVlr vlr{text(v + 2, 16), get<std::uint16_t>(v + 18), text(v + 28, 32), {}};
    const auto length = get<std::uint64_t>(v + 20);
    if (length > file_size - at - 60) {
      hd->warnings.push_back("EVLR " + std::to_string(i) + " (" + vlr.user_id +
                             ") runs past the end of the file");
      return;
    }
    at += 60 + length;
    if ((vlr.user_id != "LASF_Projection" && vlr.user_id != "LASF_Spec") || length > (1u << 24)) {
      continue;
    }
    vlr.data.resize(length);
    in.read(vlr.data.data(), static_cast<std::streamsize>(length));
    hd->kept_evlrs.append(v, 60);  // kept as stored, for a writer of the same points
    hd->kept_evlrs += vlr.data;
    hd->vlrs.push_back(std::move(vlr));
  }
}

// LAS 1.2+ colours are 16-bit, but many writers store 8-bit values in those fields. As
// PotreeConverter, CloudCompare and libtiff's colour-map check do, a file none of whose
// channels exceeds 255 holds 8-bit values, taken as they are; otherwise the top byte is the
// 8-bit colour (v >> 8 gives back k exactly for both usual widenings, k * 256 and k * 257).
// A genuinely 16-bit file that is nearly black everywhere is shown too bright: the format
// cannot tell the two apart.
void fill_frame_rgb(LasData* out) {
  std::uint16_t top = 0;
  for (const auto& c : out->rgb) top = std::max({top, c[0], c[1], c[2]});
  out->rgb_8bit = top <= 255;
  const int shift = out->rgb_8bit ? 0 : 8;
  out->frame.rgb.resize(out->rgb.size());
  for (std::size_t i = 0; i < out->rgb.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out->frame.rgb[i][k] = static_cast<std::uint8_t>(out->rgb[i][k] >> shift);
    }
  }
}

// The min corner of the stored points (not the header's bounds, which some writers leave 0 or
// stale: an origin far from the points costs float precision); the header's min corner, else
// the offset, for a file without points.
Eigen::Vector3d las_origin(const LasHeader& hd, const PointRecords& records) {
  if (records.count() == 0) return hd.min.array().isFinite().all() ? hd.min : hd.offset;
  std::int32_t lo[3];
  for (int k = 0; k < 3; ++k)
    lo[k] = get<std::int32_t>(reinterpret_cast<const char*>(records.record(0)) + 4 * k);
  for (std::size_t i = 1; i < records.count(); ++i) {
    const char* p = reinterpret_cast<const char*>(records.record(i));
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], get<std::int32_t>(p + 4 * k));
  }
  Eigen::Vector3d origin;
  for (int k = 0; k < 3; ++k) origin[k] = lo[k] * hd.scale[k] + hd.offset[k];
  return origin;
}

}  // namespace

float las_local(std::int32_t stored, int k, const LasHeader& hd, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& metres_per_unit) {
  const double crs = stored * hd.scale[k] + hd.offset[k];
  return static_cast<float>((crs - origin[k]) * metres_per_unit[k]);
}

Eigen::Vector3d las_metres_per_unit(const LasHeader& hd) {
  Eigen::Vector3d unit = Eigen::Vector3d::Ones();
  if (!hd.crs || !std::isfinite(hd.crs->unit_in_metres) || !(hd.crs->unit_in_metres > 0)) {
    return unit;  // no CRS or a geographic one: the points stay in the file's units
  }
  unit.x() = unit.y() = hd.crs->unit_in_metres;
  const double v = hd.crs->vertical_unit_in_metres;
  unit.z() = std::isfinite(v) && v > 0 ? v : hd.crs->unit_in_metres;
  return unit;
}

bool LasHeader::has_rgb() const {
  return point_format == 2 || point_format == 3 || point_format == 5 || point_format == 7 ||
         point_format == 8 || point_format == 10;
}

Expected<LasHeader> read_las_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open"};
  char h[375] = {};
  in.read(h, sizeof(h));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got < 4 || std::memcmp(h, "LASF", 4) != 0) return Error{path + ": not a LAS file"};
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec) return Error{path + ": cannot read its size"};
  auto damaged = [&path](const std::string& what) {
    return Error{path + ": damaged LAS header: " + what};
  };
  if (got < 227) {
    return damaged("the file is " + std::to_string(got) +
                   " bytes, shorter than the 227-byte header");
  }
  LasHeader hd;
  hd.version_major = static_cast<std::uint8_t>(h[24]);
  hd.version_minor = static_cast<std::uint8_t>(h[25]);
  hd.system_id = text(h + 26, 32);
  hd.software = text(h + 58, 32);
  const auto header_size = get<std::uint16_t>(h + 94);
  hd.point_offset = get<std::uint32_t>(h + 96);
  hd.vlr_count = get<std::uint32_t>(h + 100);
  const auto format_byte = static_cast<std::uint8_t>(h[104]);
  hd.record_length = get<std::uint16_t>(h + 105);
  hd.point_count = get<std::uint32_t>(h + 107);
  for (int k = 0; k < 3; ++k) {
    hd.scale[k] = get<double>(h + 131 + 8 * k);
    hd.offset[k] = get<double>(h + 155 + 8 * k);
    hd.max[k] = get<double>(h + 179 + 16 * k);
    hd.min[k] = get<double>(h + 187 + 16 * k);
  }
  if (hd.version_major != 1 || hd.version_minor > 4) {
    return Error{path + ": signature is 'LASF' but version " + std::to_string(hd.version_major) +
                 "." + std::to_string(hd.version_minor) +
                 " is not a LAS version (1.0-1.4): damaged header or unsupported file"};
  }
  // The header sizes of LAS 1.0-1.2, 1.3 and 1.4.
  const std::uint16_t min_header = hd.version_minor >= 4 ? 375 : hd.version_minor == 3 ? 235 : 227;
  if (header_size < min_header) {
    return damaged("header size " + std::to_string(header_size) + " is smaller than LAS 1." +
                   std::to_string(hd.version_minor) + "'s " + std::to_string(min_header) +
                   " bytes");
  }
  if (hd.point_offset < header_size) {
    return damaged("point data offset " + std::to_string(hd.point_offset) + " is inside the " +
                   std::to_string(header_size) + "-byte header");
  }
  if (hd.point_offset > file_size) {
    return damaged("point data offset " + std::to_string(hd.point_offset) +
                   " lies beyond the end of the " + std::to_string(file_size) + "-byte file");
  }
  if (hd.version_minor >= 4 && got >= 375) {
    const auto count64 = get<std::uint64_t>(h + 247);
    if (count64 != 0) hd.point_count = count64;
  }
  static const char* kAxis[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(hd.scale[k]) || hd.scale[k] == 0.0) {
      std::ostringstream v;
      v << hd.scale[k];
      return damaged(std::string(kAxis[k]) + " scale " + v.str() +
                     " is not a non-zero finite number");
    }
    if (!std::isfinite(hd.offset[k])) {
      return damaged(std::string(kAxis[k]) + " offset is not a finite number");
    }
  }
  read_vlrs(in, header_size, &hd);
  // LASzip marks a compressed file by bit 7 of the format id (bit 6 too for some writers) and
  // describes the compression in its VLR; a format byte that is neither is damage, not LAZ.
  const int base_format = format_byte & 0x3F;
  if (format_byte & 0xC0) {
    bool laszip = false;
    for (const auto& v : hd.vlrs) laszip = laszip || v.user_id == "laszip encoded";
    if (laszip || (base_format <= 10 && is_laz_name(path))) return Error{laz_message(path)};
    return damaged("point format byte " + std::to_string(format_byte) + " is not a LAS point " +
                   "format (0-10), and no LASzip VLR says the file is LAZ");
  }
  hd.point_format = format_byte;
  if (hd.point_format > 10) {
    return damaged("point format " + std::to_string(hd.point_format) +
                   " is not a LAS point format (0-10)");
  }
  if (hd.record_length < kFormatSize[hd.point_format]) {
    return damaged("point record length " + std::to_string(hd.record_length) +
                   " is shorter than format " + std::to_string(hd.point_format) + "'s " +
                   std::to_string(kFormatSize[hd.point_format]) + " bytes");
  }
  if (hd.version_minor >= 4 && got >= 375) {
    read_evlrs(in, get<std::uint64_t>(h + 235), get<std::uint32_t>(h + 243), file_size, &hd);
  }
  hd.crs = las_crs(hd.vlrs, &hd.warnings);
  hd.extra_fields =
      las_extra_fields(hd.vlrs, kFormatSize[hd.point_format], hd.record_length, &hd.warnings);
  return hd;
}

std::uint64_t las_memory_needed(const LasHeader& hd) {
  // The records as stored, the cloud, labels, classes and returns, colours (as stored and
  // 8-bit), GPS time and the extra-byte values: what read_las allocates per point.
  const std::uint64_t per_point = hd.record_length + sizeof(Cloud::PointType) + 4 +
                                  (hd.has_rgb() ? 9 : 0) + (hd.has_gps_time() ? 8 : 0) +
                                  8 * hd.extra_fields.size();
  return hd.point_count * per_point;
}

std::size_t las_format_size(int format) {
  return format >= 0 && format <= 10 ? kFormatSize[format] : 0;
}

std::vector<LasVlr> las_record_vlrs(const PointRecords& records) {
  LasHeader hd;
  const std::string& h = records.header;
  if (records.format != "las" || h.size() < 227) return {};
  hd.vlr_count = get<std::uint32_t>(h.data() + 100);
  hd.point_offset = static_cast<std::uint32_t>(h.size());
  std::istringstream head(h);
  read_vlrs(head, get<std::uint16_t>(h.data() + 94), &hd);
  // The kept EVLRs hold only LASF_Projection / LASF_Spec records, one after the other.
  std::istringstream tail(records.trailer);
  std::uint32_t evlrs = 0;
  for (std::size_t at = 0; at + 60 <= records.trailer.size(); ++evlrs) {
    at += 60 + get<std::uint64_t>(records.trailer.data() + at + 20);
  }
  read_evlrs(tail, 0, evlrs, records.trailer.size(), &hd);
  return hd.vlrs;
}

Expected<LasData> read_las(const std::string& path) {
  if (is_laz_name(path)) return Error{laz_message(path)};
  auto header = read_las_header(path);
  if (!header.ok()) return Error{header.error()};
  return read_las(path, *header);
}

Expected<LasData> read_las(const std::string& path, const LasHeader& hd) {
  if (is_laz_name(path)) return Error{laz_message(path)};
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  // The points the file can hold, compared without forming point_count * record_length (a
  // 64-bit LAS 1.4 count can overflow it and pass a byte comparison).
  const std::uint64_t room = ec || file_size < hd.point_offset ? 0 : file_size - hd.point_offset;
  if (ec || hd.record_length == 0 || hd.point_count > room / hd.record_length) {
    return Error{path + ": truncated: the header promises " + std::to_string(hd.point_count) +
                 " points of " + std::to_string(hd.record_length) + " bytes after byte " +
                 std::to_string(hd.point_offset) + ", the file has " + std::to_string(file_size) +
                 " bytes"};
  }
  if (auto s = check_memory(path, hd.point_count, las_memory_needed(hd), available_memory());
      !s.ok()) {
    return Error{s.error()};
  }
  LasData out;
  out.header = hd;
  const Eigen::Vector3d unit = las_metres_per_unit(hd);
  auto records = std::make_shared<PointRecords>();
  records->format = "las";
  records->layout = hd.point_format;
  records->stride = hd.record_length;
  records->bytes.resize(static_cast<std::size_t>(hd.point_count) * hd.record_length);
  records->header.resize(hd.point_offset);
  records->trailer = hd.kept_evlrs;
  const std::size_t n = hd.point_count;
  const int f = hd.point_format;
  const bool extended = f >= 6;
  const std::size_t gps_at = extended ? 22 : 20;
  const std::size_t rgb_at = extended ? 30 : (f == 2 ? 20 : 28);
  out.classification.resize(n);
  out.extra.assign(hd.extra_fields.size(), std::vector<double>(n));
  out.return_number.resize(n);
  out.number_of_returns.resize(n);
  if (hd.has_rgb()) out.rgb.resize(n);
  if (hd.has_gps_time()) out.gps_time.resize(n);
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(n);
  std::ifstream in(path, std::ios::binary);
  if (!in.read(records->header.data(), static_cast<std::streamsize>(hd.point_offset))) {
    return Error{path + ": read error in the header"};
  }
  // Up to 4 MB of records at a time (a record may be 64 KB long: extra bytes).
  constexpr std::size_t kBufferBytes = std::size_t{1} << 22;
  const std::size_t chunk =
      std::max<std::size_t>(1, std::min<std::size_t>(n, kBufferBytes / hd.record_length));
  std::vector<char> buf(chunk * hd.record_length);
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t m = std::min(chunk, n - first);
    in.read(buf.data(), static_cast<std::streamsize>(m * hd.record_length));
    if (static_cast<std::size_t>(in.gcount()) != m * hd.record_length) {
      return Error{path + ": read error at point " + std::to_string(first)};
    }
    std::memcpy(records->bytes.data() + first * hd.record_length, buf.data(), m * hd.record_length);
  }
  out.origin = las_origin(hd, *records);
  for (std::size_t i = 0; i < n; ++i) {
    const char* p = reinterpret_cast<const char*>(records->record(i));
    auto& q = (*cloud)[i];
    q.x = las_local(get<std::int32_t>(p), 0, hd, out.origin, unit);
    q.y = las_local(get<std::int32_t>(p + 4), 1, hd, out.origin, unit);
    q.z = las_local(get<std::int32_t>(p + 8), 2, hd, out.origin, unit);
    q.intensity = get<std::uint16_t>(p + 12);
    q.ring = 0;
    q.time = 0.0f;
    const auto returns = static_cast<std::uint8_t>(p[14]);
    out.return_number[i] = extended ? returns & 0x0F : returns & 0x07;
    out.number_of_returns[i] = extended ? returns >> 4 : (returns >> 3) & 0x07;
    out.classification[i] =
        extended ? static_cast<std::uint8_t>(p[16]) : static_cast<std::uint8_t>(p[15]) & 0x1F;
    if (hd.has_gps_time()) out.gps_time[i] = get<double>(p + gps_at);
    for (std::size_t e = 0; e < hd.extra_fields.size(); ++e) {
      out.extra[e][i] = las_extra_value(hd.extra_fields[e], p);
    }
    if (hd.has_rgb()) {
      for (int k = 0; k < 3; ++k) out.rgb[i][k] = get<std::uint16_t>(p + rgb_at + 2 * k);
    }
  }
  auto& g = out.frame.georef;
  if (!out.gps_time.empty()) {
    const double t0 = *std::min_element(out.gps_time.begin(), out.gps_time.end());
    for (std::size_t i = 0; i < n; ++i) (*cloud)[i].time = static_cast<float>(out.gps_time[i] - t0);
    g.gps_time_origin = t0;
  }
  if (hd.has_rgb()) fill_frame_rgb(&out);
  records->rgb_shift = hd.has_rgb() && !out.rgb_8bit ? 8 : 0;
  out.frame.labels = out.classification;  // ASPRS classes are the frame's labels
  out.frame.records = std::move(records);
  g.origin = out.origin;
  g.metres_per_unit = unit;
  g.scale = hd.scale;
  g.offset = hd.offset;
  if (hd.crs) {
    g.crs = hd.crs->geo;
    g.unit = hd.crs->linear_unit;
  }
  out.frame.frame_id = "las";
  out.frame.fields = {"x", "y", "z", "intensity", "classification", "return_number"};
  if (hd.has_gps_time()) out.frame.fields.push_back("gps_time");
  if (hd.has_rgb()) out.frame.fields.insert(out.frame.fields.end(), {"red", "green", "blue"});
  out.frame.cloud = cloud;
  return out;
}

}  // namespace agrimap::io
