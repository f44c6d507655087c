// BreezySLAM / CoreSLAM .dat logs (Hokuyo URG-04LX on a wheeled rover). Hand-written: the
// format is BreezySLAM's own (its Python loader is not packaged in Debian).
#pragma once

#include <string>

#include "io/laser_logs/laser_log_dataset.h"

namespace agrimap::io {

// Rover geometry of the Paris Mines rover (see ../shared/data/README.md).
struct BreezyRover {
  double wheel_radius = 0.077;    // [m]
  double half_axle = 0.165;       // [m] wheel to rover centre
  double ticks_per_turn = 2000;   // encoder ticks per wheel revolution
  double laser_offset_x = 0.145;  // [m] laser ahead of the axle
};

// Line: timestamp_usec, ?, left_ticks, right_ticks, 20 more fields, then 682 ranges [mm]
// over 240 deg. Ranges below 70 mm become NaN (invalid). Odometry integrates the encoder
// ticks (cumulative counts) from the first line's pose at the origin.
Expected<LaserLog> read_breezyslam_dat(const std::string& path, const BreezyRover& rover = {});

}  // namespace agrimap::io
