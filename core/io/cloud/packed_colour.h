// PCL's packed point colour, shared by the PCD/PLY reader (cloud_io.cpp) and the PointCloud2
// conversion (ros1_convert.cpp): one 4-byte `rgb` (float32 bits) or `rgba` (uint32) field per
// point holding 0x00RRGGBB (0xAARRGGBB for rgba) in little-endian order. Internal to
// agrimap_io. The datatype codes are the same in pcl::PCLPointField and sensor_msgs::PointField.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <string>

namespace agrimap::io {

inline bool is_colour_field(const std::string& name) { return name == "rgb" || name == "rgba"; }

// INT32 (5), UINT32 (6) or FLOAT32 (7), one element: the layouts PCL and RViz read as colour.
inline bool is_packed_colour(std::uint8_t datatype, std::uint32_t count) {
  return count == 1 && (datatype == 5 || datatype == 6 || datatype == 7);
}

inline std::array<std::uint8_t, 3> unpack_colour(const std::uint8_t* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, 4);
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
          static_cast<std::uint8_t>(v)};
}

// Written with a zero top byte, so that the float32 `rgb` stays a finite number.
inline void pack_colour(const std::array<std::uint8_t, 3>& c, std::uint8_t* p) {
  const std::uint32_t v = std::uint32_t{c[0]} << 16 | std::uint32_t{c[1]} << 8 | c[2];
  std::memcpy(p, &v, 4);
}

}  // namespace agrimap::io
