#include "model/occupancy_grid.h"

#include <cmath>

namespace agrimap {

Eigen::Vector2d GridGeometry::world_to_grid(const Eigen::Vector2d& p_map) const {
  const double c = std::cos(origin.yaw), s = std::sin(origin.yaw);
  const double dx = p_map.x() - origin.x, dy = p_map.y() - origin.y;
  // Inverse rotation of the origin, then metres -> cells.
  return Eigen::Vector2d(c * dx + s * dy, -s * dx + c * dy) / resolution;
}

Eigen::Vector2i GridGeometry::world_to_cell(const Eigen::Vector2d& p_map) const {
  const Eigen::Vector2d g = world_to_grid(p_map);
  // Clamp before the cast: far-away (or NaN) points stay outside instead of overflowing int.
  const auto to_cell = [](double v) {
    if (!(v > -1e9)) return -1000000000;
    if (v > 1e9) return 1000000000;
    return static_cast<int>(std::floor(v));
  };
  return Eigen::Vector2i(to_cell(g.x()), to_cell(g.y()));
}

Eigen::Vector2d GridGeometry::cell_centre(int cx, int cy) const {
  const double gx = (cx + 0.5) * resolution, gy = (cy + 0.5) * resolution;
  const double c = std::cos(origin.yaw), s = std::sin(origin.yaw);
  return Eigen::Vector2d(origin.x + c * gx - s * gy, origin.y + s * gx + c * gy);
}

bool GridGeometry::operator==(const GridGeometry& o) const {
  return width == o.width && height == o.height && resolution == o.resolution &&
         origin.x == o.origin.x && origin.y == o.origin.y && origin.yaw == o.origin.yaw;
}

OccupancyGrid OccupancyGrid::make(const GridGeometry& geometry, std::int8_t fill) {
  OccupancyGrid grid;
  grid.geometry = geometry;
  grid.data.assign(geometry.cell_count(), fill);
  return grid;
}

bool OccupancyGrid::valid() const {
  if (geometry.width < 0 || geometry.height < 0 || !(geometry.resolution > 0.0)) return false;
  if (data.size() != geometry.cell_count()) return false;
  for (const std::int8_t v : data) {
    if (v < -1 || v > 100) return false;
  }
  return true;
}

std::int8_t OccupancyGrid::value_at(const Eigen::Vector2d& p_map) const {
  const Eigen::Vector2i c = geometry.world_to_cell(p_map);
  return geometry.contains(c.x(), c.y()) ? at(c.x(), c.y()) : kUnknown;
}

std::size_t product_bytes(const OccupancyGrid& grid) {
  std::size_t bytes = sizeof(grid) + grid.data.capacity() + grid.frame_id.capacity();
  if (grid.geo) bytes += grid.geo->wkt.capacity();
  return bytes;
}

}  // namespace agrimap
