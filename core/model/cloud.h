// One sensor point cloud with its stamp and frame.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/point_types.h"

namespace agrimap {

struct PointCloudFrame {
  double stamp = 0.0;                  // [s] sensor time of the sweep start
  std::string frame_id;                // frame the points are expressed in
  std::shared_ptr<const Cloud> cloud;  // never null for a valid frame
  std::vector<std::string> fields;     // fields the source really had (x y z intensity ...)
  // Optional per-point ground truth, one entry per point of `cloud` or empty when absent:
  // semantic class (PointCloud2 field `label`) and object / plant id (field `plant_id`).
  std::vector<std::uint8_t> labels;
  std::vector<std::uint32_t> instances;
  // Optional per-point colour as 8-bit sRGB (LAS, PCD `rgb`/`rgba`, PLY red green blue,
  // PointCloud2 packed `rgb`/`rgba`), one entry per point of `cloud` or empty when absent.
  // A step that drops, merges or reorders points must carry labels, instances and rgb along
  // with them (or clear those it cannot), never leave them stale; readers still check
  // has_rgb() (and the sizes of labels / instances) before indexing.
  std::vector<std::array<std::uint8_t, 3>> rgb;
  bool has_field(const std::string& name) const;
  bool has_rgb() const { return cloud && !rgb.empty() && rgb.size() == cloud->size(); }
};

// Approximate memory of a frame [bytes], used by the step cache's budget.
std::size_t product_bytes(const PointCloudFrame& frame);

}  // namespace agrimap
