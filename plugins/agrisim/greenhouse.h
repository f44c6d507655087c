// The afpcp paper's simulated greenhouse (Sec. 2.2.2, 2.3.1): three suspended-crop rows,
// 3.985 m long, 1.3 m high, 1.2 m apart, a set of plants every ~0.2 m separated by 0.08 m
// gaps, aluminium support rods, glass walls and a floor. Leaves are discs of 21.2 cm^2 mean
// area; their number follows the leaf area density (LAD). Lower LADs keep a deterministic
// subset of the full-density leaves, as the paper pruned 10 % of the leaves at a time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "scene.h"

namespace agrimap::agrisim {

struct GreenhouseConfig {
  int rows = 3;
  double row_length = 3.985;   // [m] first to last leaf of a row
  double row_height = 1.3;     // [m] top of the canopy
  double canopy_bottom = 0.3;  // [m] lowest leaves
  double canopy_width = 0.4;   // [m] across the row
  double row_spacing = 1.2;    // [m] centre to centre
  double plant_pitch = 0.2;    // [m] nominal plant-set spacing along the row
  double row_gap = 0.08;       // [m] empty gap between plant sets (the paper's true gap)
  double rod_spacing = 1.0;    // [m] support rods along the row (and one at each end)
  double lad = 5.301;          // [m^2/m^3] leaf area density of this run
  double lad_full = 5.301;     // [m^2/m^3] density before pruning
  double leaf_area = 21.2e-4;  // [m^2] mean leaf area
  double margin_x = 1.6;       // [m] floor beyond the row ends, to the glass walls
  double margin_y = 1.5;       // [m] from the outer rows to the side walls
  double wall_height = 2.5;    // [m]
  std::uint64_t seed = 1;
};

// Geometry the evaluation needs: each row's footprint in the map frame [m].
struct RowFootprint {
  double y;             // row centre line
  double x_min, x_max;  // extent of the leaves
  double half_width;    // canopy half width
};

struct Greenhouse {
  Scene scene;
  std::vector<RowFootprint> rows;
  std::size_t leaves = 0;
  double x_min, x_max, y_min, y_max;  // [m] inside of the walls
};

Greenhouse build_greenhouse(const GreenhouseConfig& config);

}  // namespace agrimap::agrisim
