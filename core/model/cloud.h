// One sensor point cloud with its stamp and frame.
#pragma once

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
  bool has_field(const std::string& name) const;
};

// Approximate memory of a frame [bytes], used by the step cache's budget.
std::size_t product_bytes(const PointCloudFrame& frame);

}  // namespace agrimap
