#include "io/las/las_writer.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "pipeline/version.h"

namespace agrimap::io {
namespace {

constexpr std::uint16_t kHeaderSize = 375;
constexpr std::uint16_t kVlrHeaderSize = 54;

template <class T>
void put(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));  // LAS is little-endian, as are the targets we build for
}

void put_text(char* p, const std::string& s, std::size_t n) {
  std::memcpy(p, s.data(), std::min(s.size(), n));  // the rest stays NUL
}

std::uint16_t record_length(int format) { return format == 6 ? 30 : format == 7 ? 36 : 38; }

Expected<std::string> wkt_of(const std::string& path, const LasWriteOptions& o) {
  if (!o.wkt.empty() || o.epsg <= 0) return o.wkt;
  OGRSpatialReference srs;
  CPLPushErrorHandler(CPLQuietErrorHandler);  // the error below says what went wrong
  const OGRErr err = srs.importFromEPSG(o.epsg);
  CPLPopErrorHandler();
  if (err != OGRERR_NONE) {
    return Error{path + ": unknown EPSG code " + std::to_string(o.epsg)};
  }
  char* text = nullptr;
  if (srs.exportToWkt(&text) != OGRERR_NONE || !text) {
    CPLFree(text);
    return Error{path + ": GDAL cannot express EPSG:" + std::to_string(o.epsg) + " as WKT"};
  }
  std::string wkt(text);
  CPLFree(text);
  return wkt;
}

// LAS stores intensity as uint16 and its users read it as the sensor's own integer scale
// (0..255 for most spinning LiDARs), so the value is written as it is, rounded to the nearest
// integer. One that does not round into 0..65535 would have to be clamped or rescaled
// behind the user's back: it is an error naming the point and the value instead.
Status check_intensity(const std::string& path, std::size_t i, float v) {
  if (v >= -0.5f && v < 65535.5f) return {};  // false for NaN as well
  std::ostringstream text;
  text << v;
  return Error{path + ": point " + std::to_string(i) + " has intensity " + text.str() +
               ", which a LAS intensity (an integer 0..65535) cannot hold"};
}

}  // namespace

Status write_las(const std::string& path, const LasData& d, const LasWriteOptions& o) {
  if (o.point_format < 6 || o.point_format > 8) {
    return Error{path + ": LAS point format " + std::to_string(o.point_format) +
                 " cannot be written (6, 7 or 8)"};
  }
  if (!d.frame.cloud) return Error{path + ": the cloud has no points array"};
  const auto& cloud = *d.frame.cloud;
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* what) -> Status {
    if (size != 0 && size != n) {
      return Error{path + ": " + std::to_string(size) + " " + what + " for " + std::to_string(n) +
                   " points"};
    }
    return {};
  };
  for (auto s :
       {check(d.classification.size(), "classes"), check(d.rgb.size(), "colours"),
        check(d.gps_time.size(), "GPS times"), check(d.return_number.size(), "return numbers"),
        check(d.number_of_returns.size(), "return counts")}) {
    if (!s.ok()) return s;
  }
  const bool rgb = o.point_format >= 7;
  if (rgb && d.rgb.size() != n) {
    return Error{path + ": LAS point format " + std::to_string(o.point_format) +
                 " needs a colour per point"};
  }
  for (int k = 0; k < 3; ++k) {
    if (!(o.scale[k] > 0) || !std::isfinite(o.scale[k])) {
      return Error{path + ": LAS scale must be positive"};
    }
  }
  const Eigen::Vector3d offset = d.origin.array().round().matrix();
  // Integer coordinates: bounds checked against int32 before anything is written, then
  // computed again while writing (cheaper than keeping 12 bytes per point).
  auto quantise = [&](std::size_t i, int k) {
    const auto& p = cloud[i];
    const double w = (k == 0 ? p.x : k == 1 ? p.y : p.z) + d.origin[k];
    return std::round((w - offset[k]) / o.scale[k]);
  };
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double q = quantise(i, k);
      if (!std::isfinite(q) || q < std::numeric_limits<std::int32_t>::min() ||
          q > std::numeric_limits<std::int32_t>::max()) {
        return Error{path + ": point " + std::to_string(i) +
                     " lies outside the range the LAS scale can store"};
      }
      lo[k] = std::min(lo[k], q);
      hi[k] = std::max(hi[k], q);
    }
    if (auto s = check_intensity(path, i, cloud[i].intensity); !s.ok()) return s;
  }
  const std::uint16_t rec = record_length(o.point_format);
  auto crs = wkt_of(path, o);
  if (!crs.ok()) return Error{crs.error()};
  const std::string wkt = crs->empty() ? std::string() : *crs + '\0';
  const bool has_vlr = !wkt.empty();
  if (wkt.size() > 65535) return Error{path + ": the CRS WKT is too long for a LAS VLR"};
  const std::uint32_t point_offset =
      kHeaderSize + (has_vlr ? kVlrHeaderSize + static_cast<std::uint32_t>(wkt.size()) : 0);

  char h[kHeaderSize] = {};
  std::memcpy(h, "LASF", 4);
  put<std::uint16_t>(h + 6, static_cast<std::uint16_t>((o.adjusted_gps_time ? 1 : 0) | 0x10));
  h[24] = 1, h[25] = 4;
  put_text(h + 26, o.system_id, 32);
  put_text(h + 58, o.software.empty() ? std::string("agrimap ") + kVersion : o.software, 32);
  put<std::uint16_t>(h + 90, static_cast<std::uint16_t>(o.creation_day));
  put<std::uint16_t>(h + 92, static_cast<std::uint16_t>(o.creation_year));
  put<std::uint16_t>(h + 94, kHeaderSize);
  put<std::uint32_t>(h + 96, point_offset);
  put<std::uint32_t>(h + 100, has_vlr ? 1u : 0u);
  h[104] = static_cast<char>(o.point_format);
  put<std::uint16_t>(h + 105, rec);
  // Legacy point counts stay 0: formats 6-10 only have the 64-bit ones.
  std::uint64_t by_return[15] = {};
  for (int k = 0; k < 3; ++k) {
    put<double>(h + 131 + 8 * k, o.scale[k]);
    put<double>(h + 155 + 8 * k, offset[k]);
    put<double>(h + 179 + 16 * k, n ? hi[k] * o.scale[k] + offset[k] : 0.0);
    put<double>(h + 187 + 16 * k, n ? lo[k] * o.scale[k] + offset[k] : 0.0);
  }
  put<std::uint64_t>(h + 247, n);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = d.return_number.empty() ? 1 : d.return_number[i];
    if (r >= 1 && r <= 15) ++by_return[r - 1];
  }
  for (int k = 0; k < 15; ++k) put<std::uint64_t>(h + 255 + 8 * k, by_return[k]);

  return write_atomically(path, [&](const std::string& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path + ": cannot create the file"};
    out.write(h, kHeaderSize);
    if (has_vlr) {
      char v[kVlrHeaderSize] = {};
      put_text(v + 2, "LASF_Projection", 16);
      put<std::uint16_t>(v + 18, 2112);
      put<std::uint16_t>(v + 20, static_cast<std::uint16_t>(wkt.size()));
      put_text(v + 22, "OGC coordinate system WKT", 32);
      out.write(v, kVlrHeaderSize);
      out.write(wkt.data(), static_cast<std::streamsize>(wkt.size()));
    }
    constexpr std::size_t kChunk = 65536;
    std::vector<char> buf(kChunk * rec);
    for (std::size_t first = 0; first < n; first += kChunk) {
      const std::size_t m = std::min(kChunk, n - first);
      std::fill(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(m * rec), '\0');
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = first + j;
        char* p = buf.data() + j * rec;
        const auto& q = cloud[i];
        for (int k = 0; k < 3; ++k)
          put<std::int32_t>(p + 4 * k, static_cast<std::int32_t>(quantise(i, k)));
        put<std::uint16_t>(p + 12, static_cast<std::uint16_t>(std::lround(q.intensity)));
        const int r = d.return_number.empty() ? 1 : d.return_number[i];
        const int nr = d.number_of_returns.empty() ? 1 : d.number_of_returns[i];
        p[14] = static_cast<char>((r & 0x0F) | ((nr & 0x0F) << 4));
        p[16] = static_cast<char>(d.classification.empty() ? 0 : d.classification[i]);
        put<double>(p + 22, d.gps_time.empty() ? static_cast<double>(q.time) : d.gps_time[i]);
        if (rgb) {
          for (int k = 0; k < 3; ++k) put<std::uint16_t>(p + 30 + 2 * k, d.rgb[i][k]);
        }
      }
      out.write(buf.data(), static_cast<std::streamsize>(m * rec));
    }
    out.close();
    if (!out) return Error{path + ": write error (disk full?)"};
    return {};
  });
}

}  // namespace agrimap::io
