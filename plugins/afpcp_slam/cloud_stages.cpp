#include "cloud_stages.h"

#include <cmath>
#include <limits>
#include <map>

namespace agrimap::afpcp {

int horizontal_ring(const Cloud& cloud_sensor) {
  std::map<int, std::pair<double, std::size_t>> sums;  // ring -> (sum elevation, count)
  for (const auto& p : cloud_sensor.points) {
    const double rho = std::hypot(p.x, p.y);
    if (!(rho > 1e-6) || !std::isfinite(p.z)) continue;
    auto& s = sums[p.ring];
    s.first += std::atan2(p.z, rho);
    ++s.second;
  }
  int best = -1;
  double best_abs = std::numeric_limits<double>::infinity();
  for (const auto& [ring, s] : sums) {
    const double mean = std::abs(s.first / static_cast<double>(s.second));
    if (mean < best_abs - 1e-9) best = ring, best_abs = mean;
  }
  return best;
}

RoiResult apply_roi(const Cloud& cloud_sensor, const RoiOptions& o) {
  RoiResult out;
  out.ring = o.rings == RingSelection::kHorizontal ? horizontal_ring(cloud_sensor) : -1;
  out.cloud.points.reserve(cloud_sensor.size());
  for (const auto& p : cloud_sensor.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (out.ring >= 0 && p.ring != out.ring) continue;
    const double rho = std::hypot(p.x, p.y);
    if (rho < o.range_min || rho > o.range_max) continue;
    const double z_base = p.z + o.sensor_height;
    if (o.height_filter && (z_base < o.min_height || z_base > o.max_height)) continue;
    PointXYZIRT q = p;
    q.z = static_cast<float>(z_base);
    out.cloud.points.push_back(q);
  }
  out.cloud.width = static_cast<std::uint32_t>(out.cloud.points.size());
  out.cloud.height = 1;
  out.cloud.is_dense = true;
  return out;
}

LaserScan project_to_scan(const Cloud& cloud, int bins, double range_min, double range_max,
                          double stamp, const std::string& frame_id) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.frame_id = frame_id;
  const double r = 2.0 * M_PI / bins;  // angular resolution, paper: 2 pi / 1800
  scan.angle_min = -M_PI;
  scan.angle_increment = r;
  scan.range_min = range_min;
  scan.range_max = range_max;
  scan.ranges.assign(static_cast<std::size_t>(bins), std::numeric_limits<float>::infinity());
  scan.intensities.assign(static_cast<std::size_t>(bins), 0.0f);
  for (const auto& p : cloud.points) {
    const double rho = std::sqrt(double(p.x) * p.x + double(p.y) * p.y);  // formula 2
    if (!std::isfinite(rho)) continue;
    const double theta = std::atan2(p.y, p.x);  // formula 3, in [-pi, pi]
    // Formula 4; the bin is centred on its beam angle, so round rather than floor.
    long index = std::lround((theta + M_PI) / r);
    if (index >= bins) index -= bins;
    if (index < 0) index += bins;
    const auto i = static_cast<std::size_t>(index);
    if (rho < scan.ranges[i]) {  // the minimum over all rings
      scan.ranges[i] = static_cast<float>(rho);
      scan.intensities[i] = p.intensity;
    }
  }
  return scan;
}

}  // namespace agrimap::afpcp
