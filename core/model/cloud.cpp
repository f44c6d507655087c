#include "model/cloud.h"

#include <cstdint>

namespace agrimap {

bool PointCloudFrame::has_field(const std::string& name) const {
  for (const auto& f : fields) {
    if (f == name) return true;
  }
  return false;
}

std::size_t product_bytes(const PointCloudFrame& frame) {
  std::size_t b = sizeof(frame) + frame.frame_id.size() +
                  frame.labels.size() * sizeof(std::uint8_t) +
                  frame.instances.size() * sizeof(std::uint32_t) + frame.rgb.size() * 3;
  for (const auto& f : frame.fields) b += sizeof(f) + f.size();
  return b + (frame.cloud ? frame.cloud->size() * sizeof(PointXYZIRT) : 0);
}

}  // namespace agrimap
