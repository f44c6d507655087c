// Piecewise ground filter of the maize semantic-LOAM paper (Sec. 2.3): ROI pass-through, range
// slices from the beam geometry (formulas 1-2), IQR gating of z (formulas 3-4), a RANSAC plane
// per slice and near-to-far validation. The Table 3 baselines are modes of the same filter.
// Points are in the level frame: the LiDAR origin, x ahead, z up (the mount tilt removed).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "model/point_types.h"

namespace agrimap::maize {

// kPiecewise: the paper's method; the others fit one plane to the whole ROI (Table 3).
enum class GroundMode { kPiecewise, kRansac, kIqrRansac, kIqrLeastSquares };

struct GroundOptions {
  GroundMode mode = GroundMode::kPiecewise;
  double x_behind = 10.0, x_max = 10.0;  // [m] ROI from -x_behind to x_max (paper: 0..10)
  double y_half = 5.0;                   // [m] ROI half width across (paper: +-5)
  double sensor_height = 1.2;            // [m] h, LiDAR above the ground
  double lowest_beam = -0.436332;        // [rad] alpha_b, lowest ring's elevation (-25 deg)
  double beam_step = 0.0225189;          // [rad] delta alpha, vertical resolution (40/31 deg)
  double tilt = -0.174533;               // [rad] alpha_L, mount pitch, down < 0 (-10 deg)
  int rings_per_slice = 3;               // eta
  double iqr_coefficient = 0.5;          // gate k: [Q1 - k IQR, Q3 + k IQR]
  double ransac_threshold = 0.04;        // [m] inlier distance of the plane RANSAC
  int ransac_iterations = 60;
  double max_normal_angle = 0.261799;  // [rad] validation (15 deg)
  double max_offset = 0.05;            // [m] validation height step between slices
  double ground_distance = 0.05;       // [m] points below this height over their plane: ground
  std::uint64_t seed = 1;
  bool deskew = false;  // points moved to the sweep's stamp by the wheel motion (deskew.h)
};

// n . p + d = 0 with n a unit normal pointing up.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  double distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }  // [m], + above
  double z_at(double x, double y) const { return -(d + n.x() * x + n.y() * y) / n.z(); }
};

struct GroundSlice {
  double r_min = 0.0, r_max = 0.0;  // [m] horizontal range band
  Plane plane;
  std::size_t points = 0;  // in the slice (before gating)
  bool fitted = false;     // its own fit passed validation (else the previous plane)
};

struct GroundResult {
  std::vector<GroundSlice> slices;   // near to far
  std::vector<std::uint8_t> ground;  // per input point: 1 ground
  std::vector<std::string> warnings;
  // The plane under the horizontal range r [m].
  const Plane& plane_at(double r) const;
  // Height [m] of p over the ground plane of its slice.
  double height(const Eigen::Vector3d& p) const;
};

// Slice edges R_0 < R_1 < ... [m] from the beam geometry (formulas 1-2); the last slice ends
// at the ROI's far corner.
std::vector<double> slice_edges(const GroundOptions& o);

// The filter on level-frame points already inside the ROI (level_roi()).
GroundResult filter_ground(const Cloud& level, const GroundOptions& o);

// Sensor-frame points into the level frame (tilt removed), finite and inside the ROI;
// `kept` receives their indices into `sensor`, `non_finite` the count of NaN/inf points.
Cloud level_roi(const Cloud& sensor, const GroundOptions& o, std::vector<int>* kept,
                std::size_t* non_finite);

}  // namespace agrimap::maize
