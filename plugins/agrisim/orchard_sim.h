// An orchard or vineyard run as the phase-correlation paper records it (Sec. 4.1): the robot
// drives the lane between the two rows once, with 1 m of run-up at each end, at constant
// speed; a planar laser at `mount_height` scans the rows; noisy wheel odometry optional.
#pragma once

#include <cstdint>

#include "laser2d.h"
#include "model/expected.h"
#include "motion.h"
#include "orchard.h"
#include "pipeline/context.h"
#include "recording.h"

namespace agrimap::agrisim {

// The orchard robot's wheels: left +1 %, right -0.5 % radius error, 5 % slip noise (rougher
// ground than the greenhouse's); other figures as OdometryModel's. Inline and noexcept: with a
// member initialiser that may throw, GCC 12 -O3 warns (falsely) maybe-uninitialized about the
// strings of the table's probe Config (param_binding.h).
inline OdometryModel orchard_odometry() noexcept {
  OdometryModel m;
  m.left_scale_error = 0.01;
  m.right_scale_error = -0.005;
  m.slip_noise = 0.05;
  return m;
}

struct OrchardRunConfig {
  OrchardConfig scene;
  Laser2dConfig laser;
  OdometryModel odometry = orchard_odometry();
  double mount_height = 0.4;    // [m] laser above the ground: 0.4 sees trunks, 1.2 the canopy
  double speed = 0.5;           // [m/s]
  bool record_odometry = true;  // write /odom and its TF besides /scan
  double time_offset = 1000.0;  // [s] stamp of the start
  std::uint64_t seed = 1;       // of the motion and the laser noise
  Compression compression = Compression::kLz4;  // of the bag's chunks
};

struct OrchardRun {
  SimRecording recording;  // orchard.bag: /scan, /odom, /tf, /tf_static
  std::size_t scans = 0, plants = 0;
};

// Progress and cancel through `ctx`; an error when cancelled.
Expected<OrchardRun> simulate_orchard(const OrchardRunConfig& config, pipeline::Context& ctx);

}  // namespace agrimap::agrisim
