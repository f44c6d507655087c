#include "model/laser_scan.h"

#include <cmath>

namespace agrimap {

double LaserScan::angle_max() const {
  return ranges.empty() ? angle_min : angle(ranges.size() - 1);
}

bool LaserScan::valid(std::size_t i) const {
  const float r = ranges[i];
  return std::isfinite(r) && r >= range_min && (range_max <= 0.0 || r <= range_max);
}

std::size_t LaserScan::valid_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i) n += valid(i) ? 1 : 0;
  return n;
}

std::size_t product_bytes(const LaserScan& scan) {
  return sizeof(LaserScan) + scan.frame_id.size() +
         (scan.ranges.capacity() + scan.intensities.capacity()) * sizeof(float);
}

}  // namespace agrimap
