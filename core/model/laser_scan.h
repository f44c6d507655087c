// One planar laser scan, as sensor_msgs/LaserScan carries it: beam i points at
// angle_min + i * angle_increment [rad] about +z of `frame_id`, counter-clockwise from +x.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace agrimap {

struct LaserScan {
  double stamp = 0.0;            // [s] time of the first beam
  std::string frame_id;          // sensor frame
  double angle_min = 0.0;        // [rad] angle of beam 0
  double angle_increment = 0.0;  // [rad] between consecutive beams
  double time_increment = 0.0;   // [s] between consecutive beams (0 when unknown)
  double scan_time = 0.0;        // [s] between scans (0 when unknown)
  double range_min = 0.0;        // [m] readings below are invalid
  double range_max = 0.0;        // [m] readings above are invalid / no return
  // [m]; +inf = no return, -inf = too close, NaN = invalid reading (ROS REP 117).
  std::vector<float> ranges;
  std::vector<float> intensities;  // device units; empty when the sensor gives none

  std::size_t size() const { return ranges.size(); }
  double angle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  double angle_max() const;  // [rad] angle of the last beam
  // True when ranges[i] is finite and within [range_min, range_max].
  bool valid(std::size_t i) const;
  std::size_t valid_count() const;
};

// Approximate memory of a scan [bytes], used by the step cache's budget.
std::size_t product_bytes(const LaserScan& scan);

}  // namespace agrimap
