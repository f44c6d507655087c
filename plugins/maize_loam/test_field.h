// A synthetic level-frame maize field for the tests: a sloped (optionally kinked) ground, rows
// of vertical stalks and leaf clutter, every point labelled.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "model/point_types.h"

namespace agrimap::maize::testing {

enum Kind : std::uint8_t { kGround = 1, kStalk = 4, kLeaf = 5 };

struct Field {
  Cloud cloud;
  std::vector<std::uint8_t> kind;
  std::vector<Eigen::Vector2d> stalks;  // [m] stalk positions (x, y)
};

struct FieldSpec {
  double slope_x = 0.03, slope_y = 0.02;  // dz/dx, dz/dy
  double kink_x = 1e9, kink_slope = 0.0;  // beyond kink_x the slope along x changes by this
  double sensor_height = 1.2;             // [m]
  double leaf_share = 0.3;                // leaf points per stalk point
  double stalk_height = 0.7;              // [m]
  unsigned seed = 3;
};

inline double ground_z(const FieldSpec& s, double x, double y) {
  double z = -s.sensor_height + s.slope_x * x + s.slope_y * y;
  if (x > s.kink_x) z += s.kink_slope * (x - s.kink_x);
  return z;
}

inline void add(Field* f, double x, double y, double z, Kind k) {
  PointXYZIRT p{};
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.z = static_cast<float>(z);
  f->cloud.push_back(p);
  f->kind.push_back(k);
}

// Rows at y = +-0.3, +-0.9 m, plants every 0.25 m from x = 2 to 9 m.
inline Field make_field(const FieldSpec& s) {
  Field f;
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double x = 10.0 * u(rng), y = -5.0 + 10.0 * u(rng);
    add(&f, x, y, ground_z(s, x, y) + noise(rng), kGround);
  }
  for (const double row : {-0.9, -0.3, 0.3, 0.9}) {
    for (double x = 2.0; x < 9.0; x += 0.25) {
      const double y = row + 0.01 * noise(rng);
      f.stalks.emplace_back(x, y);
      const double g = ground_z(s, x, y);
      const int n = 120;
      for (int k = 0; k < n; ++k) {
        const double h = s.stalk_height * k / n, a = 6.283 * u(rng);
        add(&f, x + 0.01 * std::cos(a), y + 0.01 * std::sin(a), g + h, kStalk);
      }
      for (int k = 0; k < static_cast<int>(n * s.leaf_share); ++k) {
        const double h = 0.3 + 0.4 * u(rng), a = 6.283 * u(rng), r = 0.06 + 0.25 * u(rng);
        add(&f, x + r * std::cos(a), y + r * std::sin(a), g + h, kLeaf);
      }
    }
  }
  return f;
}

}  // namespace agrimap::maize::testing
