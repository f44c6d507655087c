#include "greenhouse.h"

#include <cmath>
#include <random>

namespace agrimap::agrisim {

Greenhouse build_greenhouse(const GreenhouseConfig& c) {
  Greenhouse g;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = 3.14159265358979323846;
  // n plant sets and n - 1 gaps span the row exactly.
  const int sets = std::max(1, static_cast<int>(std::lround(c.row_length / c.plant_pitch)));
  const double band = (c.row_length - (sets - 1) * c.row_gap) / sets;
  const double pitch = band + c.row_gap;
  const double height = c.row_height - c.canopy_bottom;
  const double set_volume = band * c.canopy_width * height;
  const int leaves_full = static_cast<int>(std::lround(c.lad_full * set_volume / c.leaf_area));
  const double keep = c.lad_full > 0 ? c.lad / c.lad_full : 0.0;
  std::uint32_t plant_id = 1;
  for (int r = 0; r < c.rows; ++r) {
    const double y = (r - 0.5 * (c.rows - 1)) * c.row_spacing;
    g.rows.push_back({y, 0.0, c.row_length, 0.5 * c.canopy_width});
    for (int s = 0; s < sets; ++s, ++plant_id) {
      const double x0 = s * pitch;
      g.scene.add_cylinder(static_cast<float>(x0 + 0.5 * band), static_cast<float>(y), 0.005f,
                           static_cast<float>(c.canopy_bottom - 0.1),
                           static_cast<float>(c.row_height), Cls::kStem, plant_id);
      for (int l = 0; l < leaves_full; ++l) {
        // Draw every leaf's values even when pruned, so that the kept leaves of a lower LAD
        // are exactly a subset of the higher LAD's leaves.
        const double area = c.leaf_area * (0.6 + 0.8 * u(rng));  // mean c.leaf_area
        const double radius = std::sqrt(area / pi);
        const double lx = x0 + radius + (band - 2 * radius) * u(rng);
        const double ly = y + (u(rng) - 0.5) * (c.canopy_width - 2 * radius);
        const double lz = c.canopy_bottom + height * u(rng);
        const double tilt = 0.5 * pi * u(rng), az = 2 * pi * u(rng);
        const bool kept = u(rng) < keep;
        if (!kept) continue;
        const Vec3 n(static_cast<float>(std::sin(tilt) * std::cos(az)),
                     static_cast<float>(std::sin(tilt) * std::sin(az)),
                     static_cast<float>(std::cos(tilt)));
        g.scene.add_disc(
            Vec3(static_cast<float>(lx), static_cast<float>(ly), static_cast<float>(lz)), n,
            static_cast<float>(radius), Cls::kLeaf, plant_id);
        ++g.leaves;
      }
    }
    // 30 mm aluminium profiles: at both row ends and every rod_spacing in between.
    const int rods = std::max(1, static_cast<int>(std::floor(c.row_length / c.rod_spacing)));
    for (int k = 0; k <= rods; ++k) {
      const double x = std::min(k * c.rod_spacing, c.row_length);
      g.scene.add_cylinder(static_cast<float>(x), static_cast<float>(y), 0.015f, 0.f,
                           static_cast<float>(c.row_height + 0.2), Cls::kRod, 0);
    }
  }
  const double half_y = 0.5 * (c.rows - 1) * c.row_spacing + c.margin_y;
  g.x_min = -c.margin_x, g.x_max = c.row_length + c.margin_x;
  g.y_min = -half_y, g.y_max = half_y;
  const float h = static_cast<float>(c.wall_height), t = 0.05f;
  const float x0 = static_cast<float>(g.x_min), x1 = static_cast<float>(g.x_max);
  const float y0 = static_cast<float>(g.y_min), y1 = static_cast<float>(g.y_max);
  g.scene.add_box({x0 - 1, y0 - 1, -0.1f}, {x1 + 1, y1 + 1, 0.f}, Cls::kGround, 0);
  g.scene.add_box({x0 - t, y0 - t, 0}, {x1 + t, y0, h}, Cls::kWall, 1);
  g.scene.add_box({x0 - t, y1, 0}, {x1 + t, y1 + t, h}, Cls::kWall, 2);
  g.scene.add_box({x0 - t, y0, 0}, {x0, y1, h}, Cls::kWall, 3);
  g.scene.add_box({x1, y0, 0}, {x1 + t, y1, h}, Cls::kWall, 4);
  g.scene.commit();
  return g;
}

}  // namespace agrimap::agrisim
