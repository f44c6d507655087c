#include "ground_filter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry_fit.h"

namespace agrimap::maize {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr std::size_t kMinSlicePoints = 10;  // fewer: the slice keeps the previous plane
// [m] first accepted slice vs the level prior: 2-3 % slopes and 8 cm bumps under a 1.2 m
// sensor, well below the 0.4 m of the shortest (20-day) maize canopy.
constexpr double kPriorTolerance = 0.2;

double horizontal_range(const Eigen::Vector3d& p) { return std::hypot(p.x(), p.y()); }

// Points inside the IQR gate of z (formulas 3-4).
Points gate(const Points& pts, double k) {
  std::vector<double> z;
  z.reserve(pts.size());
  for (const auto& p : pts) z.push_back(p.z());
  double q1 = 0, q3 = 0;
  quartiles(z, &q1, &q3);
  const double lo = q1 - k * (q3 - q1), hi = q3 + k * (q3 - q1);
  Points out;
  for (const auto& p : pts) {
    if (p.z() >= lo && p.z() <= hi) out.push_back(p);
  }
  return out;
}

// One plane fit of the mode's kind to `pts`.
bool fit(const Points& pts, const GroundOptions& o, std::uint64_t seed, Plane* plane) {
  constexpr double kMaxTilt = 0.5;  // [rad] ~29 deg: a "ground" plane steeper than that is a wall
  switch (o.mode) {
    case GroundMode::kRansac:
      return fit_plane_ransac(pts, o.ransac_threshold, o.ransac_iterations, kMaxTilt, seed, plane);
    case GroundMode::kIqrLeastSquares:
      return fit_plane_lsq(gate(pts, o.iqr_coefficient), plane);
    default:
      return fit_plane_ransac(gate(pts, o.iqr_coefficient), o.ransac_threshold, o.ransac_iterations,
                              kMaxTilt, seed, plane);
  }
}

}  // namespace

const Plane& GroundResult::plane_at(double r) const {
  static const Plane kFlat;
  if (slices.empty()) return kFlat;
  for (const auto& s : slices) {
    if (r < s.r_max) return s.plane;
  }
  return slices.back().plane;
}

double GroundResult::height(const Eigen::Vector3d& p) const {
  return plane_at(horizontal_range(p)).distance(p);
}

std::vector<double> slice_edges(const GroundOptions& o) {
  const double far = std::hypot(std::max(o.x_max, o.x_behind), o.y_half);
  // Angle of the lowest beam below the horizon; R_0 where it meets flat ground (formula 1).
  const double below = -(o.lowest_beam + o.tilt);
  std::vector<double> edges;
  if (below <= 0.0 || o.sensor_height <= 0.0) return {0.0, far};
  const double a0 = kHalfPi - below;  // alpha_0 from the vertical
  edges.push_back(o.sensor_height * std::tan(a0));
  for (int i = 1;; ++i) {
    const double a = a0 + i * o.rings_per_slice * o.beam_step;  // formula 2
    if (a >= kHalfPi - 1e-3) break;
    const double r = o.sensor_height * std::tan(a);
    if (r >= far) break;
    edges.push_back(r);
  }
  edges.push_back(far);
  return edges;
}

GroundResult filter_ground(const Cloud& level, const GroundOptions& o) {
  GroundResult res;
  Points all;
  all.reserve(level.size());
  for (const auto& q : level) all.emplace_back(q.x, q.y, q.z);
  Plane prior;  // the level ground under the sensor
  prior.d = o.sensor_height;

  if (o.mode != GroundMode::kPiecewise) {
    GroundSlice s;
    s.r_max = std::numeric_limits<double>::infinity();
    s.points = all.size();
    s.fitted = fit(all, o, o.seed, &s.plane);
    if (!s.fitted) {
      s.plane = prior;
      res.warnings.push_back("ground: too few points for a plane, the level prior is used");
    }
    res.slices.push_back(s);
  } else {
    const std::vector<double> edges = slice_edges(o);
    std::vector<Points> bins(edges.size() - 1);
    for (const auto& p : all) {
      const double r = horizontal_range(p);
      if (r < edges[0]) continue;  // inside R_0 no beam reaches flat ground: plants only
      std::size_t k = 0;
      while (k + 1 < bins.size() && r >= edges[k + 1]) ++k;
      bins[k].push_back(p);
    }
    const double cos_max = std::cos(o.max_normal_angle);
    bool anchored = false;  // a slice passed the check against the level prior
    for (std::size_t k = 0; k < bins.size(); ++k) {
      GroundSlice s;
      s.r_min = edges[k];
      s.r_max = k + 1 == bins.size() ? std::numeric_limits<double>::infinity() : edges[k + 1];
      s.points = bins[k].size();
      const Plane previous = res.slices.empty() ? prior : res.slices.back().plane;
      s.plane = previous;
      Plane p;
      if (bins[k].size() >= kMinSlicePoints && fit(bins[k], o, o.seed + k, &p)) {
        // Validation near to far. The height step is taken where the slices meet, in the
        // direction of the slice's points (at its centroid a bend would count as a step).
        // Until one slice is accepted the reference is the level prior, with a tolerance for
        // the robot's pitch, roll and bumps: the nearest slices between two maize rows can
        // hold more leaves than ground, and a canopy "plane" must not be trusted.
        Eigen::Vector2d c = Eigen::Vector2d::Zero();
        for (const auto& q : bins[k]) c += q.head<2>();
        c = c.norm() > 1e-6 ? Eigen::Vector2d(c.normalized() * s.r_min) : c;
        const double tolerance = anchored ? o.max_offset : kPriorTolerance;
        const bool ok = p.n.dot(previous.n) >= cos_max &&
                        std::abs(p.z_at(c.x(), c.y()) - previous.z_at(c.x(), c.y())) < tolerance;
        if (ok) {
          s.plane = p;
          s.fitted = true;
          anchored = true;
        }
      }
      res.slices.push_back(s);
    }
  }
  res.ground.resize(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    res.ground[i] = res.height(all[i]) < o.ground_distance ? 1 : 0;
  }
  return res;
}

Cloud level_roi(const Cloud& sensor, const GroundOptions& o, std::vector<int>* kept,
                std::size_t* non_finite) {
  // base_link <- sensor is a pitch of -tilt about y (agrisim's and the paper's mount).
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(static_cast<float>(-o.tilt), Eigen::Vector3f::UnitY()).matrix();
  Cloud out;
  out.reserve(sensor.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < sensor.size(); ++i) {
    const auto& p = sensor[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++bad;
      continue;
    }
    const Eigen::Vector3f q = R * Eigen::Vector3f(p.x, p.y, p.z);
    if (q.x() < -o.x_behind || q.x() > o.x_max || std::abs(q.y()) > o.y_half) continue;
    out.push_back(at_position(p, q));
    if (kept) kept->push_back(static_cast<int>(i));
  }
  if (non_finite) *non_finite = bad;
  return out;
}

}  // namespace agrimap::maize
