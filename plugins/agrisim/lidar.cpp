#include "lidar.h"

#include <cmath>

namespace agrimap::agrisim {
namespace {

float intensity_of(Cls cls, float cos_incidence) {
  float base = 40.f;
  switch (cls) {
    case Cls::kLeaf:
      base = 60.f;
      break;
    case Cls::kStem:
    case Cls::kTrunk:
      base = 45.f;
      break;
    case Cls::kRod:
    case Cls::kPole:
      base = 150.f;
      break;
    case Cls::kWall:
      base = 90.f;
      break;
    case Cls::kGround:
      base = 25.f;
      break;
    default:
      break;
  }
  return base * (0.3f + 0.7f * cos_incidence);
}

}  // namespace

Eigen::Matrix3f tilt_rotation(double tilt_deg) {
  const double deg = 3.14159265358979323846 / 180.0;
  return Eigen::AngleAxisf(static_cast<float>(-tilt_deg * deg), Eigen::Vector3f::UnitY()).matrix();
}

agrimap::Cloud sweep(const Scene& scene, const LidarConfig& c, const SensorPoseFn& pose, double t0,
                     std::mt19937_64& rng, SweepStats* stats,
                     std::vector<std::pair<Cls, std::uint32_t>>* labels) {
  return sweep(std::vector<const Scene*>{&scene}, c, pose, t0, rng, stats, labels);
}

agrimap::Cloud sweep(const std::vector<const Scene*>& scenes, const LidarConfig& c,
                     const SensorPoseFn& pose, double t0, std::mt19937_64& rng, SweepStats* stats,
                     std::vector<std::pair<Cls, std::uint32_t>>* labels) {
  const double deg = 3.14159265358979323846 / 180.0;
  std::normal_distribution<float> noise(0.f, static_cast<float>(c.range_noise));
  std::vector<Eigen::Vector3f> dirs(static_cast<std::size_t>(c.rings));
  std::vector<float> cos_el(dirs.size()), sin_el(dirs.size());
  const Eigen::Matrix3f tilt = tilt_rotation(c.tilt);
  for (int r = 0; r < c.rings; ++r) {
    const double e = c.rings > 1
                         ? c.elevation_min + (c.elevation_max - c.elevation_min) * r / (c.rings - 1)
                         : c.elevation_min;
    cos_el[r] = static_cast<float>(std::cos(e * deg));
    sin_el[r] = static_cast<float>(std::sin(e * deg));
  }
  agrimap::Cloud cloud;
  cloud.reserve(static_cast<std::size_t>(c.rings) * c.azimuth_steps / 2);
  const double period = 1.0 / c.rate;
  const float rmin = static_cast<float>(c.range_min), rmax = static_cast<float>(c.range_max);
  for (int a = 0; a < c.azimuth_steps; ++a) {
    const double dt = period * a / c.azimuth_steps;
    const Eigen::Isometry3f T = pose(t0 + dt);
    const double az = 2.0 * 3.14159265358979323846 * a / c.azimuth_steps;
    const float ca = static_cast<float>(std::cos(az)), sa = static_cast<float>(std::sin(az));
    for (int r = 0; r < c.rings; ++r) {
      const Eigen::Vector3f d_sensor(cos_el[r] * ca, cos_el[r] * sa, sin_el[r]);
      const Eigen::Vector3f d_map = T.linear() * (tilt * d_sensor);
      if (stats) ++stats->rays;
      auto hit = cast_nearest(scenes, T.translation(), d_map, 0.f, rmax * 1.05f);
      if (!hit) continue;
      const float range = hit->t + noise(rng);
      if (range < rmin || range > rmax) continue;
      agrimap::PointXYZIRT p;
      p.getVector3fMap() = range * d_sensor;
      p.intensity = intensity_of(hit->cls, std::abs(hit->normal.dot(d_map)));
      p.ring = static_cast<std::uint16_t>(r);
      p.time = static_cast<float>(dt);
      cloud.push_back(p);
      if (labels) labels->emplace_back(hit->cls, hit->id);
      if (stats) {
        ++stats->returns;
        stats->leaf_returns += hit->cls == Cls::kLeaf ? 1 : 0;
      }
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  return cloud;
}

}  // namespace agrimap::agrisim
