#include "io/laser_logs/breezyslam_dat.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace agrimap::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kBeams = 682;
constexpr std::size_t kFirstRange = 24;
constexpr double kFieldOfView = 240.0 * kPi / 180.0;  // [rad]
constexpr double kMinRangeMm = 70.0;

}  // namespace

Expected<LaserLog> read_breezyslam_dat(const std::string& path, const BreezyRover& rover) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open"};
  LaserLog log;
  log.format = "breezyslam";
  std::string line;
  std::size_t line_no = 0, skipped = 0;
  const double metres_per_tick = 2.0 * kPi * rover.wheel_radius / rover.ticks_per_turn;
  double x = 0.0, y = 0.0, theta = 0.0, prev_left = 0.0, prev_right = 0.0, prev_t = 0.0;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ss(line);
    v.clear();
    for (double d; ss >> d;) v.push_back(d);
    if (v.empty() && line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!ss.eof() || v.size() < kFirstRange + kBeams || !std::isfinite(v[0])) {
      ++skipped;
      continue;
    }
    LaserScan scan;
    scan.stamp = v[0] * 1e-6;
    scan.frame_id = "laser";
    scan.angle_min = -kFieldOfView / 2;
    scan.angle_increment = kFieldOfView / static_cast<double>(kBeams - 1);
    scan.range_min = kMinRangeMm * 1e-3;
    scan.range_max = 5.6;  // URG-04LX
    scan.ranges.resize(kBeams);
    for (std::size_t i = 0; i < kBeams; ++i) {
      const double mm = v[kFirstRange + i];
      scan.ranges[i] = mm < kMinRangeMm ? std::numeric_limits<float>::quiet_NaN()
                                        : static_cast<float>(mm * 1e-3);
    }
    // Differential drive, midpoint integration of the encoder increments.
    const double left = v[2], right = v[3];
    Odometry o;
    o.stamp = scan.stamp;
    if (!log.odometry.empty()) {
      const double dl = (left - prev_left) * metres_per_tick;
      const double dr = (right - prev_right) * metres_per_tick;
      const double d = 0.5 * (dl + dr), dtheta = (dr - dl) / (2.0 * rover.half_axle);
      x += d * std::cos(theta + 0.5 * dtheta);
      y += d * std::sin(theta + 0.5 * dtheta);
      theta += dtheta;
      const double dt = o.stamp - prev_t;
      if (dt > 0) {
        o.linear_velocity.x() = d / dt;
        o.angular_velocity.z() = dtheta / dt;
      }
    }
    prev_left = left;
    prev_right = right;
    prev_t = o.stamp;
    o.position = {x, y, 0.0};
    o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    log.scans.push_back(std::move(scan));
    log.odometry.push_back(o);
  }
  if (skipped) {
    log.warnings.push_back(path + ": skipped " + std::to_string(skipped) + " malformed lines");
  }
  if (log.scans.empty()) {
    return Error{path + ": no BreezySLAM scan line (timestamp, ticks, " + std::to_string(kBeams) +
                 " ranges)"};
  }
  return log;
}

}  // namespace agrimap::io
