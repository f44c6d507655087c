#include "io/cloud/ply_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace agrimap::io {
namespace {

constexpr std::size_t kBlockPoints = 1 << 20;  // points per write: 26 MB with colour

// The header PCL writes for these fields (pcl/io/src/ply_io.cpp, generateHeader).
std::string header(std::size_t points, bool rgb) {
  std::string h = "ply\nformat binary_little_endian 1.0\ncomment PCL generated\nelement vertex " +
                  std::to_string(points) + "\n";
  if (rgb) {
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  }
  h += "property float x\nproperty float y\nproperty float z\nproperty float intensity\n"
       "property ushort ring\nproperty float time\nelement face 0\nelement camera 1\n";
  for (const char* f : {"view_px", "view_py", "view_pz", "x_axisx", "x_axisy", "x_axisz", "y_axisx",
                        "y_axisy", "y_axisz", "z_axisx", "z_axisy", "z_axisz", "focal", "scalex",
                        "scaley", "centerx", "centery"}) {
    h += std::string("property float ") + f + "\n";
  }
  return h +
         "property int viewportx\nproperty int viewporty\nproperty float k1\n"
         "property float k2\nend_header\n";
}

template <typename T>
char* put(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));  // PLY binary_little_endian, as the targets we build for
  return p + sizeof(T);
}

}  // namespace

Status write_ply_binary(const std::string& path, const PointCloudFrame& frame) {
  const Cloud& cloud = *frame.cloud;
  const bool rgb = frame.has_rgb();
  const std::size_t stride = (rgb ? 4 : 0) + 5 * 4 + 2;
  std::ofstream out(path, std::ios::binary);
  const std::string head = header(cloud.size(), rgb);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  std::vector<char> block(std::min(cloud.size(), kBlockPoints) * stride);
  for (std::size_t first = 0; first < cloud.size() && out; first += kBlockPoints) {
    const std::size_t last = std::min(cloud.size(), first + kBlockPoints);
    char* p = block.data();
    for (std::size_t i = first; i < last; ++i) {
      if (rgb) {
        for (int k = 0; k < 3; ++k) p = put<std::uint8_t>(p, frame.rgb[i][k]);
        p = put<std::uint8_t>(p, 255);
      }
      const PointXYZIRT& q = cloud.points[i];
      p = put(put(put(put(p, q.x), q.y), q.z), q.intensity);
      p = put(put(p, q.ring), q.time);
    }
    out.write(block.data(), static_cast<std::streamsize>(p - block.data()));
  }
  // The camera element: the sensor origin, the rows of its orientation's matrix, focal,
  // scale and centre 0, the viewport (width, height) and k1 k2 0.
  const Eigen::Matrix3f r = cloud.sensor_orientation_.toRotationMatrix();
  char camera[84];
  char* p = camera;
  for (int k = 0; k < 3; ++k) p = put(p, cloud.sensor_origin_[k]);
  for (int row = 0; row < 3; ++row) {
    for (int k = 0; k < 3; ++k) p = put(p, r(row, k));
  }
  for (int k = 0; k < 5; ++k) p = put(p, 0.0f);
  p = put(put(p, static_cast<std::int32_t>(cloud.width)), static_cast<std::int32_t>(cloud.height));
  p = put(put(p, 0.0f), 0.0f);
  out.write(camera, sizeof(camera));
  out.close();
  if (!out) return Error{path + ": write error (disk full?)"};
  return {};
}

}  // namespace agrimap::io
