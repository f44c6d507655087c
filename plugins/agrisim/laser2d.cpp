#include "laser2d.h"

#include <cmath>
#include <limits>

namespace agrimap::agrisim {

agrimap::LaserScan scan2d(const Scene& scene, const Laser2dConfig& c, const SensorPoseFn& pose,
                          double t0, std::mt19937_64& rng) {
  const double deg = 3.14159265358979323846 / 180.0;
  std::normal_distribution<float> noise(0.f, static_cast<float>(c.range_noise));
  agrimap::LaserScan s;
  const auto beams = static_cast<std::size_t>(std::lround(c.fov / c.resolution)) + 1;
  s.angle_min = -0.5 * c.fov * deg;
  s.angle_increment = c.resolution * deg;
  s.scan_time = 1.0 / c.rate;
  s.time_increment = s.scan_time * c.resolution / 360.0;  // the mirror turns a full circle
  s.range_min = c.range_min;
  s.range_max = c.range_max;
  s.ranges.resize(beams);
  s.intensities.resize(beams, 0.f);
  for (std::size_t i = 0; i < beams; ++i) {
    const Eigen::Isometry3f T = pose(t0 + static_cast<double>(i) * s.time_increment);
    const double a = s.angle(i);
    const Eigen::Vector3f d = T.linear() * Eigen::Vector3f(static_cast<float>(std::cos(a)),
                                                           static_cast<float>(std::sin(a)), 0.f);
    auto hit = scene.cast(T.translation(), d, 0.f, static_cast<float>(c.range_max) * 1.05f);
    float r = hit ? hit->t + noise(rng) : std::numeric_limits<float>::infinity();
    if (hit && r > c.range_max) r = std::numeric_limits<float>::infinity();
    if (hit && r < c.range_min) r = -std::numeric_limits<float>::infinity();
    s.ranges[i] = r;
    if (hit) s.intensities[i] = hit->cls == Cls::kLeaf ? 80.f : 150.f;
  }
  s.stamp = t0;
  return s;
}

}  // namespace agrimap::agrisim
