// Structure map (paper Sec. 2.4, formulas 2-3): the grid map rotated so that the rows run
// along y (dominant direction by Hough lines), correlated with rectangular-wave kernels over
// the crop and lane width ranges, smoothed along the rows, normalised, Otsu-thresholded and
// closed, then rotated back onto the grid.
#pragma once

#include <vector>

#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::uav {

// How the crop and lane width ranges make kernels: every crop width with every lane width
// (crossed, 6 x 6 = 36 kernels for the paper's ranges) or the i-th with the i-th (paired, 6).
enum class KernelCombination { kCrossed, kPaired };

struct StructureOptions {
  double crop_width_min = 0.2, crop_width_max = 0.7;  // [m] paper, both crops
  double lane_width_min = 1.0, lane_width_max = 1.5;  // [m] berry; apple 4.0-4.5
  double kernel_step = 0.1;                           // [m] one kernel per 10 cm of range
  KernelCombination combination = KernelCombination::kCrossed;
  double kernel_length = 0.5;     // [m] breadth b_k of the kernels along the rows
  double smoothing_length = 2.0;  // [m] moving average along the rows after correlation
  double closing_size = 0.3;      // [m] square element of the closing after Otsu
};

// A detected row in the rotated frame (rows along +y): its cross-row extent and its ends.
struct RowBand {
  double x_min = 0, x_max = 0;  // [m] across the rows
  double y_min = 0, y_max = 0;  // [m] along the row, where it is occupied
};

// The map and what the lanes step needs to find row ends.
struct StructureResult {
  OccupancyGrid map;          // 100 crop row, 0 free, -1 unknown; the grid map's geometry
  double direction = 0;       // [rad] row direction in the map frame, from +x, in [0, pi)
  double rotation = 0;        // [rad] rotation of the map frame that makes rows run along +y
  Eigen::Vector2d pivot;      // [m] map-frame point the rotation turns about
  std::vector<RowBand> rows;  // in the rotated frame (pivot at the origin), left to right
  int kernels = 0;            // kernels summed
  double otsu_level = 0;      // [0, 1] threshold on the normalised correlation

  // Map frame <-> rotated frame [m].
  Eigen::Vector2d to_rotated(const Eigen::Vector2d& p_map) const;
  Eigen::Vector2d to_map(const Eigen::Vector2d& p_rot) const;
};

// (crop width, lane width) pairs [m] of the kernels.
std::vector<std::pair<double, double>> kernel_widths(const StructureOptions& options);

// Errors: an empty or invalid grid, bad options (naming them), no occupied cells or no
// dominant line direction ("no rows found: ..."), fewer than one row band.
Expected<StructureResult> compute_structure(const OccupancyGrid& grid,
                                            const StructureOptions& options);

}  // namespace agrimap::uav

namespace agrimap::uav {
// Approximate memory [bytes], for the step cache.
inline std::size_t product_bytes(const StructureResult& s) {
  return sizeof(s) + s.map.data.size() + s.rows.size() * sizeof(RowBand);
}
}  // namespace agrimap::uav
