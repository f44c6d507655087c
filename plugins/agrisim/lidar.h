// A spinning multi-ring LiDAR (RS-LiDAR-16 / RS-LiDAR-32 / VLP-16 style): rings at fixed
// elevations, a fixed number of azimuth steps per turn, one turn per sweep. Every firing
// uses the sensor pose at its own time, so motion distorts the sweep as on a real robot;
// points are expressed in the sensor frame at their firing time, with `time` relative to the
// sweep start, as the drivers publish them.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "model/point_types.h"
#include "scene.h"

namespace agrimap::agrisim {

struct LidarConfig {
  int rings = 16;
  double elevation_min = -15.0;  // [deg] lowest ring
  double elevation_max = 15.0;   // [deg] highest ring
  int azimuth_steps = 1800;      // firings per turn
  double rate = 10.0;            // [Hz] turns per second
  double range_min = 0.2;        // [m]
  double range_max = 100.0;      // [m]
  double range_noise = 0.02;     // [m] standard deviation
  // [deg] pitch of the sensor about the y axis of the pose it is given (down < 0). Points are
  // in the tilted sensor's own frame, so the mount -> sensor transform carries this pitch
  // (see tilt_rotation).
  double tilt = 0.0;
};

// Rotation of the tilted sensor in its mount frame.
Eigen::Matrix3f tilt_rotation(double tilt_deg);

struct SweepStats {
  std::size_t rays = 0, returns = 0, leaf_returns = 0;
};

// Pose of the sensor in the map frame at time t [s].
using SensorPoseFn = std::function<Eigen::Isometry3f(double t)>;

// Casts one sweep starting at t0; per-point labels (class, object id) are appended to
// `labels` when it is not null, in point order.
agrimap::Cloud sweep(const Scene& scene, const LidarConfig& config, const SensorPoseFn& pose,
                     double t0, std::mt19937_64& rng, SweepStats* stats = nullptr,
                     std::vector<std::pair<Cls, std::uint32_t>>* labels = nullptr);
// The same over several scenes (nearest hit wins), e.g. static terrain plus moving leaves.
agrimap::Cloud sweep(const std::vector<const Scene*>& scenes, const LidarConfig& config,
                     const SensorPoseFn& pose, double t0, std::mt19937_64& rng,
                     SweepStats* stats = nullptr,
                     std::vector<std::pair<Cls, std::uint32_t>>* labels = nullptr);

}  // namespace agrimap::agrisim
