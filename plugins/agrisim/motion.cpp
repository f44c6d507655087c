#include "motion.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace agrimap::agrisim {

Path Path::boustrophedon(const std::vector<double>& aisles, double x_start, double x_end) {
  Path p;
  const double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i < aisles.size(); ++i) {
    const bool forward = i % 2 == 0;
    Pose2 s{forward ? x_start : x_end, aisles[i], forward ? 0.0 : pi};
    p.pieces_.push_back({s, x_end - x_start, 0.0});
    if (i + 1 < aisles.size()) {
      const double radius = 0.5 * (aisles[i + 1] - aisles[i]);
      // Turn left when going +x and the next aisle is at larger y, and vice versa.
      const double k = (forward ? 1.0 : -1.0) / radius;
      Pose2 e{forward ? x_end : x_start, aisles[i], s.yaw};
      p.pieces_.push_back({e, pi * std::abs(radius), k});
    }
  }
  return p;
}

double Path::length() const {
  double l = 0;
  for (const auto& piece : pieces_) l += piece.length;
  return l;
}

Pose2 Path::at(double s) const {
  s = std::max(0.0, s);
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    if (s > p.length && i + 1 < pieces_.size()) {
      s -= p.length;
      continue;
    }
    s = std::min(s, p.length);
    if (p.curvature == 0.0) {
      return {p.start.x + s * std::cos(p.start.yaw), p.start.y + s * std::sin(p.start.yaw),
              p.start.yaw};
    }
    const double r = 1.0 / p.curvature, yaw = p.start.yaw + s * p.curvature;
    return {p.start.x + r * (std::sin(yaw) - std::sin(p.start.yaw)),
            p.start.y - r * (std::cos(yaw) - std::cos(p.start.yaw)), yaw};
  }
  return {};
}

void simulate_motion(const Path& path, double speed, const OdometryModel& m, std::uint64_t seed,
                     std::vector<TruthSample>* truth, std::vector<OdomSample>* odom) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 1.0 / m.rate;
  const double duration = path.length() / speed;
  const auto steps = static_cast<std::size_t>(std::ceil(duration / dt));
  Pose2 est = path.at(0.0);
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = std::min(i * dt, duration);
    const double s = t * speed;
    truth->push_back({t, path.at(s)});
    // The mean twist over the coming interval, so that exact wheel readings integrate to
    // the true path even across the joins between straight pieces and turns.
    Twist2 tw;
    if (i < steps) {
      const double s_next = std::min((i + 1) * dt, duration) * speed;
      tw = {(s_next - s) / dt, (path.at(s_next).yaw - path.at(s).yaw) / dt};
    }
    // True wheel speeds, then what the encoders report with radius errors and slip.
    const double vl = tw.v - tw.w * m.half_axle, vr = tw.v + tw.w * m.half_axle;
    const double ml = vl * (1 + m.left_scale_error) + m.slip_noise * std::abs(vl) * n(rng);
    const double mr = vr * (1 + m.right_scale_error) + m.slip_noise * std::abs(vr) * n(rng);
    const Twist2 meas{0.5 * (ml + mr), (mr - ml) / (2 * m.half_axle)};
    odom->push_back({t, est, meas});
    // Midpoint integration to the next sample.
    const double yaw_mid = est.yaw + 0.5 * meas.w * dt;
    est.x += meas.v * dt * std::cos(yaw_mid);
    est.y += meas.v * dt * std::sin(yaw_mid);
    est.yaw += meas.w * dt;
  }
}

}  // namespace agrimap::agrisim
