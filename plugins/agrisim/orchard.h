// The phase-correlation paper's orchard and vineyard rows (Sec. 4.1): two plant rows either
// side of the robot's lane, 16 m or 32 m long, seen by a 2D laser at 0.4 m (trunks, posts,
// grass) or 1.2 m (canopy). Apple trees have thick trunks and round crowns; vines thin
// trunks on a trellis wire with a hedge-like canopy between 0.9 and 1.9 m.
#pragma once

#include <cstdint>
#include <string>

#include "scene.h"

namespace agrimap::agrisim {

struct OrchardConfig {
  std::string variant = "apple";  // "apple" or "vineyard"
  double row_length = 16.0;       // [m]
  double lane_width = 3.0;        // [m] row centre to row centre across the lane
  double plant_spacing = 1.0;     // [m] along the row
  double post_spacing = 6.0;      // [m] trellis posts
  double missing_plants = 0.05;   // share of plants left out
  double lad = 1.5;               // [m^2/m^3] leaf area density of the crowns
  std::uint64_t seed = 1;
};

struct Orchard {
  Scene scene;
  double lane_y = 0.0;          // [m] centre line of the lane the robot drives
  double x_min = 0, x_max = 0;  // [m] extent of the rows
  std::size_t plants = 0;
};

Orchard build_orchard(const OrchardConfig& config);

}  // namespace agrimap::agrisim
