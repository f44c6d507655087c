#include "orchard.h"

#include <cmath>
#include <random>

namespace agrimap::agrisim {

Orchard build_orchard(const OrchardConfig& c) {
  Orchard o;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const bool vine = c.variant == "vineyard";
  const double pi = 3.14159265358979323846;
  o.x_min = 0.0, o.x_max = c.row_length;
  const auto plants = static_cast<int>(std::floor(c.row_length / c.plant_spacing)) + 1;
  std::uint32_t id = 1;
  for (double side : {-0.5, 0.5}) {
    const double y = side * c.lane_width;
    for (int k = 0; k < plants; ++k, ++id) {
      const bool missing = u(rng) < c.missing_plants;
      const double x = k * c.plant_spacing + (u(rng) - 0.5) * 0.1;
      const double ty = y + (u(rng) - 0.5) * 0.06;
      // Crown: apple an ellipsoid from 0.8 to 2.8 m; vine a hedge from 0.9 to 1.9 m.
      const double r_trunk = vine ? 0.03 + 0.01 * u(rng) : 0.06 + 0.03 * u(rng);
      const double crown_z0 = vine ? 0.9 : 0.8, crown_z1 = vine ? 1.9 : 2.8;
      const double crown_rx = vine ? 0.5 * c.plant_spacing : 0.8, crown_ry = vine ? 0.3 : 0.7;
      const double volume = 4.0 / 3.0 * pi * crown_rx * crown_ry * 0.5 * (crown_z1 - crown_z0);
      const double leaf_radius = vine ? 0.06 : 0.035;  // [m]
      const int leaves = static_cast<int>(c.lad * volume / (pi * leaf_radius * leaf_radius));
      for (int l = 0; l < leaves; ++l) {  // draw even when missing: same scene otherwise
        double dx, dy, dz;
        do {
          dx = 2 * u(rng) - 1, dy = 2 * u(rng) - 1, dz = 2 * u(rng) - 1;
        } while (dx * dx + dy * dy + dz * dz > 1.0);
        const double tilt = 0.5 * pi * u(rng), az = 2 * pi * u(rng);
        const auto radius = static_cast<float>(leaf_radius);
        if (missing) continue;
        o.scene.add_disc(
            Vec3(
                static_cast<float>(x + dx * crown_rx), static_cast<float>(ty + dy * crown_ry),
                static_cast<float>(0.5 * (crown_z0 + crown_z1) + dz * 0.5 * (crown_z1 - crown_z0))),
            Vec3(static_cast<float>(std::sin(tilt) * std::cos(az)),
                 static_cast<float>(std::sin(tilt) * std::sin(az)),
                 static_cast<float>(std::cos(tilt))),
            radius, Cls::kLeaf, id);
      }
      if (missing) continue;
      o.scene.add_cylinder(static_cast<float>(x), static_cast<float>(ty),
                           static_cast<float>(r_trunk), 0.f, static_cast<float>(crown_z0 + 0.2),
                           Cls::kTrunk, id);
      ++o.plants;
    }
    for (double px = 0.0; px <= c.row_length + 1e-9; px += c.post_spacing) {
      o.scene.add_cylinder(static_cast<float>(px), static_cast<float>(y + 0.05), 0.04f, 0.f, 2.0f,
                           Cls::kPole, 0);
    }
  }
  o.scene.add_box({-20, -20, -0.1f}, {static_cast<float>(c.row_length) + 20, 20, 0.f}, Cls::kGround,
                  0);
  o.scene.commit();
  return o;
}

}  // namespace agrimap::agrisim
