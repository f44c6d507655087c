// Synthetic orchard inputs for the uav_lanes tests: a row raster and a cloud of rows.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "model/cloud.h"
#include "model/occupancy_grid.h"

namespace agrimap::uav::testing {

struct Rows {
  int count = 5;
  double spacing = 2.0;   // [m] centre to centre
  double width = 0.5;     // [m] crop row
  double length = 20.0;   // [m]
  double angle = 0.0;     // [rad] rotation of the layout (0: rows along +y)
  double margin = 4.0;    // [m] headland around the rows
  double height = 1.2;    // [m] of the plants (clouds)
  double density = 60.0;  // [points/m^2] (clouds)
  unsigned seed = 5;
};

// Point in the layout frame (rows along +y, row i centred on x = i spacing) -> world.
inline Eigen::Vector2d layout_to_world(const Rows& r, double x, double y) {
  return Eigen::Rotation2Dd(r.angle) * Eigen::Vector2d(x, y);
}
// Is a layout-frame point on a crop row?
inline bool on_row(const Rows& r, double x, double y) {
  if (y < 0 || y > r.length) return false;
  const double k = std::round(x / r.spacing);
  return k >= 0 && k < r.count && std::abs(x - k * r.spacing) <= r.width / 2;
}
inline Eigen::Vector2d world_to_layout(const Rows& r, const Eigen::Vector2d& p) {
  return Eigen::Rotation2Dd(-r.angle) * p;
}

// Occupancy raster of the rows (100 on a row, 0 elsewhere) at `res` [m], with `gaps` share of
// 0.6 m plant slots missing.
inline OccupancyGrid row_raster(const Rows& r, double res, double gaps = 0.0) {
  GridGeometry g;
  g.resolution = res;
  const double w = (r.count - 1) * r.spacing + 2 * r.margin, h = r.length + 2 * r.margin;
  const double ext = std::hypot(w, h);
  g.origin = {-ext, -ext, 0.0};
  g.width = g.height = static_cast<int>(2 * ext / res);
  OccupancyGrid grid = OccupancyGrid::make(g, OccupancyGrid::kUnknown);
  std::mt19937 rng(r.seed);
  std::vector<bool> missing(10000);
  for (std::size_t i = 0; i < missing.size(); ++i)
    missing[i] = std::uniform_real_distribution<>(0, 1)(rng) < gaps;
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      const Eigen::Vector2d l = world_to_layout(r, g.cell_centre(cx, cy));
      if (l.x() < -r.margin || l.x() > (r.count - 1) * r.spacing + r.margin || l.y() < -r.margin ||
          l.y() > r.length + r.margin) {
        continue;
      }
      const int slot = static_cast<int>(std::floor(l.y() / 0.6)) * 16 +
                       static_cast<int>(std::round(l.x() / r.spacing));
      const bool gap = slot >= 0 && slot < 10000 && missing[static_cast<std::size_t>(slot)];
      grid.at(cx, cy) = on_row(r, l.x(), l.y()) && !gap ? 100 : 0;
    }
  }
  return grid;
}

// A cloud of the rows: ground on a 2 % slope with 2 cm noise, plant tops (half-ellipse
// profile across the row) where a row is; points in the world frame.
inline PointCloudFrame row_cloud(const Rows& r) {
  std::mt19937 rng(r.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  const double w = (r.count - 1) * r.spacing + 2 * r.margin, h = r.length + 2 * r.margin;
  auto cloud = std::make_shared<Cloud>();
  const auto n = static_cast<std::size_t>(w * h * r.density);
  PointCloudFrame f;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = -r.margin + w * u(rng), y = -r.margin + h * u(rng);
    const Eigen::Vector2d p = layout_to_world(r, x, y);
    double z = 0.02 * p.x() + noise(rng);
    std::uint8_t cls = 2;
    if (on_row(r, x, y)) {
      const double d = (x - std::round(x / r.spacing) * r.spacing) / (r.width / 2);
      z += r.height * std::sqrt(std::max(0.0, 1 - d * d));
      cls = 5;
    }
    PointXYZIRT q{};
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = static_cast<float>(z);
    cloud->push_back(q);
    f.labels.push_back(cls);
  }
  f.cloud = cloud;
  f.fields = {"x", "y", "z"};
  return f;
}

}  // namespace agrimap::uav::testing
