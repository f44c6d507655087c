// The semantic-LOAM paper's maize field (Sec. 2.1, 3.1, Table 2): rows of maize plants at
// 20, 48, 60 or 95 days of growth (mean heights 0.40 / 0.73 / 0.82 / 2.12 m) on uneven
// ground (a slope along and across the rows plus random bumps). A plant is a stalk (vertical
// cylinder) and leaves: long arching blades, each a chain of overlapping discs that narrows to
// the tip. Stalks barely move; leaves sway in the wind, so their discs are placed anew for
// every sweep (leaves_at), with seeded per-leaf phases.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "model/expected.h"
#include "scene.h"

namespace agrimap::agrisim {

enum class GrowthStage { kDay20, kDay48, kDay60, kDay95 };

// "20", "48", "60" or "95"; an error names the value.
agrimap::Expected<GrowthStage> parse_growth_stage(const std::string& days);
int growth_days(GrowthStage stage);

// Plant shape of one growth stage (means; plants vary around them).
struct StageShape {
  double height;        // [m] mean plant height (the paper's Table 2)
  double stalk_radius;  // [m]
  int leaves;           // per plant
  double leaf_length;   // [m] longest leaf
  double leaf_width;    // [m] at the base
};
StageShape stage_shape(GrowthStage stage);

struct MaizeConfig {
  GrowthStage stage = GrowthStage::kDay48;
  int rows = 10;
  double row_length = 20.0;     // [m]
  double row_spacing = 0.6;     // [m]
  double plant_spacing = 0.25;  // [m] along the row
  double plant_jitter = 0.03;   // [m] std of the plant position around its nominal place
  double height_spread = 0.08;  // relative std of plant height
  double slope_along = 0.02;    // dz/dx along the rows
  double slope_across = 0.01;   // dz/dy across the rows
  double bumps_per_100m2 = 4.0;
  double bump_height = 0.08;  // [m] mean amplitude (bumps and hollows)
  double bump_radius = 0.8;   // [m] Gaussian sigma
  double headland = 8.0;      // [m] bare ground beyond the row ends and the outer rows
  double wind = 0.05;         // [m] leaf-tip sway amplitude
  double mesh_step = 0.1;     // [m] terrain triangle size
  std::uint64_t seed = 1;
};

struct Bump {
  double x, y, height, sigma;  // [m]; height < 0 is a hollow
};

struct Leaf {
  Eigen::Vector3d node;  // [m] attachment on the stalk
  double azimuth;        // [rad] direction the blade grows
  double rise;           // [rad] initial angle above horizontal
  double length, width;  // [m]
  double phase, freq;    // wind sway
};

struct MaizePlant {
  std::uint32_t id;  // 1-based; the `plant_id` of its points
  int row;
  double x, y, z;       // [m] stalk base on the ground
  double stalk_radius;  // [m]
  double stalk_height;  // [m] above the base
  double height;        // [m] highest point above the base
  std::vector<Leaf> leaves;
};

struct MaizeField {
  MaizeConfig config;
  std::vector<Bump> bumps;
  std::vector<MaizePlant> plants;
  std::vector<double> row_y;          // [m] row centre lines
  double x_min, x_max, y_min, y_max;  // [m] extent of the terrain
  Scene fixed;  // terrain mesh (class ground) and stalks (class stem, id = plant id)

  // Height of the true ground surface at (x, y) [m] (the mesh interpolates it).
  double ground(double x, double y) const;
  // Replaces `leaves`' contents by every leaf disc at time t [s] (class leaf, id = plant id).
  void leaves_at(double t, Scene* leaves) const;
};

MaizeField build_maize_field(const MaizeConfig& config);

}  // namespace agrimap::agrisim
