#include "grid_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace agrimap::uav {

Eigen::Vector2d to_map(const CloudGeoref& g, float x, float y) {
  return {g.to_crs(0, x), g.to_crs(1, y)};
}

Expected<OccupancyGrid> build_grid_map(const PointCloudFrame& frame, const csf::Cloth& cloth,
                                       const GridOptions& o) {
  if (!(o.cell_size > 0)) return Error{"grid: cell_size must be > 0"};
  if (!(o.full_ratio > 0 && o.full_ratio <= 1)) return Error{"grid: full_ratio must be in (0, 1]"};
  const auto& pts = frame.cloud->points;
  // The cell in CRS units; cells line up with multiples of it in the CRS.
  const double res = o.cell_size / frame.georef.metres_per_unit.x();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const Eigen::Vector2d m = to_map(frame.georef, p.x, p.y);
    lo[0] = std::min(lo[0], m.x()), lo[1] = std::min(lo[1], m.y());
    hi[0] = std::max(hi[0], m.x()), hi[1] = std::max(hi[1], m.y());
  }
  if (lo[0] > hi[0]) return Error{"grid: the cloud has no finite point"};
  GridGeometry g;
  g.resolution = res;
  g.origin.x = std::floor(lo[0] / res) * res;
  g.origin.y = std::floor(lo[1] / res) * res;
  const double w = std::floor((hi[0] - g.origin.x) / res) + 1,
               h = std::floor((hi[1] - g.origin.y) / res) + 1;
  // 9 bytes a cell here, and the structure step's float rasters: 4e8 cells are ~3.6 GB.
  if (w * h > 4e8) {
    char n[32];
    std::snprintf(n, sizeof n, "%.2g", w * h);
    return Error{std::string("grid: ") + n +
                 " cells, more than 4e8: raise cell_size (or set unit_m for a cloud in feet)"};
  }
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  std::vector<std::uint32_t> ground(g.cell_count(), 0), other(g.cell_count(), 0);
  for (const auto& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector2d m = to_map(frame.georef, p.x, p.y);  // the grid has no yaw
    const int cx = static_cast<int>(std::floor((m.x() - g.origin.x) / res));
    const int cy = static_cast<int>(std::floor((m.y() - g.origin.y) / res));
    if (!g.contains(cx, cy)) continue;
    const bool high = p.z - cloth.height_at(p.x, p.y) > o.height_threshold;
    ++(high ? other : ground)[g.index(cx, cy)];
  }
  OccupancyGrid grid = OccupancyGrid::make(g);
  for (std::size_t i = 0; i < grid.data.size(); ++i) {
    const double n = ground[i] + other[i];
    if (n > 0) {
      const double share = std::min(1.0, other[i] / n / o.full_ratio);
      grid.data[i] = static_cast<std::int8_t>(std::lround(100.0 * share));
    }
  }
  if (!frame.georef.crs.wkt.empty() || frame.georef.crs.epsg > 0) grid.geo = frame.georef.crs;
  return grid;
}

}  // namespace agrimap::uav
