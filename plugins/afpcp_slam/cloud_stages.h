// The cloud stages before SLAM: the region of interest (paper Sec. 2.2.1) and the adaptive
// vertical projection of a cloud onto a planar scan (formulas 1-4).
#pragma once

#include <string>

#include "model/cloud.h"
#include "model/laser_scan.h"

namespace agrimap::afpcp {

// Which rings the ROI keeps: all of them (AF-PCP), or the one nearest 0 deg elevation, what a
// 2D laser at sensor height sees (the control group).
enum class RingSelection { kAll, kHorizontal };

// Region of interest, in the base (floor) frame.
struct RoiOptions {
  double sensor_height = 0.75;  // [m] sensor origin above base_link (z offset of T_base_sensor)
  bool height_filter = true;    // keep min_height <= z <= max_height
  double min_height = 0.5;      // [m] above the floor
  double max_height = 1.5;      // [m] above the floor
  double range_min = 0.2;       // [m] horizontal range from the sensor origin
  double range_max = 15.0;      // [m] horizontal range from the sensor origin
  RingSelection rings = RingSelection::kAll;
};

// Result of the ROI stage: the kept points, moved into the base frame (z + sensor_height;
// x, y, intensity, ring and time unchanged), and which ring was kept (-1: all).
struct RoiResult {
  Cloud cloud;
  int ring = -1;
};

// Ring whose points have the mean elevation [rad] nearest 0 as seen from the sensor origin;
// -1 for an empty cloud. `cloud` in the sensor frame.
int horizontal_ring(const Cloud& cloud_sensor);

// Applies the ROI to a cloud in the sensor frame; see RoiResult.
RoiResult apply_roi(const Cloud& cloud_sensor, const RoiOptions& options);

// The projection stage: formulas 1-4 with the ROI's range band, and the sweep duration the
// scan carries.
struct ProjectionOptions {
  int angular_bins = 1800;  // bins over 2 pi; r = 2 pi / angular_bins [rad]
  double range_min = 0.2;   // [m] horizontal range from the sensor (the ROI's)
  double range_max = 15.0;  // [m] horizontal range from the sensor (the ROI's)
  double scan_time = 0.1;   // [s] duration of one sweep, LaserScan::scan_time
};

// Formulas 1-4: each point's horizontal range rho = sqrt(x^2 + y^2) (2) and bearing
// theta = atan2(y, x) (3) fall into bin index = (theta + pi) / r (4), r = 2 pi / bins; each
// bin keeps the minimum rho over all rings, with that point's intensity. Beams without a
// point are +inf. `cloud` in a frame whose origin is the scan centre (x forward, z up);
// the scan has angle_min = -pi, angle_increment = r.
LaserScan project_to_scan(const Cloud& cloud, int bins, double range_min, double range_max,
                          double stamp, const std::string& frame_id);

}  // namespace agrimap::afpcp
