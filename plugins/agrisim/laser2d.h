// A planar laser range finder (SICK TiM310 style: 270 deg field of view, 1 deg steps,
// 15 Hz, 0.05-4 m): one horizontal fan per scan, beams fired in sequence over the turn.
#pragma once

#include <random>

#include "lidar.h"
#include "model/laser_scan.h"

namespace agrimap::agrisim {

struct Laser2dConfig {
  double fov = 270.0;         // [deg] centred on +x
  double resolution = 1.0;    // [deg] between beams
  double rate = 15.0;         // [Hz]
  double range_min = 0.05;    // [m]
  double range_max = 4.0;     // [m]
  double range_noise = 0.02;  // [m] standard deviation
};

// One scan from t0; beams without a return within range_max are +inf (REP 117).
agrimap::LaserScan scan2d(const Scene& scene, const Laser2dConfig& config, const SensorPoseFn& pose,
                          double t0, std::mt19937_64& rng);

}  // namespace agrimap::agrisim
