// Cloth Simulation Filter (Zhang et al. 2016, "An Easy-to-Use Airborne LiDAR Data Filtering
// Method Based on Cloth Simulation"): a cloth of particles on a regular grid falls under
// gravity onto the upside-down cloud, stops where it meets the (inverted) lowest points, and
// its internal constraints keep it from sinking into gaps between them. Points within
// `class_threshold` of the cloth are ground. Plain C++ (no Qt, no PCL, no agrimap core), with
// a progress / cancel hook per iteration.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace agrimap::csf {

// CSF's parameters, with the defaults of the paper and of its reference code.
struct CsfOptions {
  double cloth_resolution = 0.5;  // [m] spacing of the cloth particles
  int rigidness = 3;              // 1 steep slopes, 2 relief, 3 flat (constraint passes)
  double time_step = 0.65;        // [s] of one Verlet step (CSF's dt)
  int iterations = 500;           // at most this many simulation steps
  double class_threshold = 0.5;   // [m] distance to the cloth below which a point is ground
  // After the simulation, snap movable particles beside settled ones onto their terrain
  // height when it is within class_threshold (CSF's slope post-processing, "bSloopSmooth").
  bool slope_smooth = true;
};

// Points as x y z floats [m] with `stride` bytes from one point to the next (a
// pcl::PointCloud's points, or a packed float[3] array with stride 12), read in place.
struct PointView {
  const float* xyz = nullptr;
  std::size_t count = 0;
  std::size_t stride = 3 * sizeof(float);
  const float* at(std::size_t i) const {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(xyz) + i * stride);
  }
};

// The settled cloth, back in the cloud's upright frame: heights [m] on a regular grid whose
// particle (i, j) sits at (x0 + i r, y0 + j r).
struct Cloth {
  double x0 = 0.0, y0 = 0.0;  // [m] position of particle (0, 0)
  double resolution = 0.5;    // [m]
  int width = 0, height = 0;  // particles along x, y
  std::vector<float> z;       // [m] row-major, index = j * width + i
  // Bilinear height of the cloth at (x, y) [m]; clamped to the border outside the grid.
  double height_at(double x, double y) const;
};

// Returns false to cancel the simulation (checked once per iteration).
using CsfProgress = std::function<bool(int iteration, int max_iterations)>;

struct CsfResult {
  Cloth cloth;
  std::vector<std::uint8_t> ground;  // per input point: 1 ground, 0 not (non-finite: 0)
  std::size_t ground_count = 0;
  std::size_t skipped = 0;  // non-finite points (left non-ground)
  int iterations = 0;       // simulation steps done
  bool converged = false;   // stopped because the largest height change fell below the limit
  bool cancelled = false;   // the progress hook returned false (ground is then empty)
  double max_change = 0.0;  // [m] largest particle height change of the last step
  std::string error;        // why nothing was filtered (bad option, no finite point); else empty
  std::vector<std::string> warnings;
  bool ok() const { return error.empty(); }
};

// Error text for options CSF cannot run with (one line naming the parameter), empty when fine.
std::string validate(const CsfOptions& options);

// Runs the filter. Throws nothing; an invalid option or a cloud without any finite point
// gives a result whose `error` says so (every point non-ground).
CsfResult run_csf(const PointView& points, const CsfOptions& options,
                  const CsfProgress& progress = {});

}  // namespace agrimap::csf
