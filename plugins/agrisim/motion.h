// The robot's true motion (straight passes along the aisles joined by half-circle turns at
// the row ends, at constant speed) and the wheel odometry a differential drive reports,
// with wheel-radius errors and speed-proportional slip so that dead reckoning drifts.
#pragma once

#include <cstdint>
#include <vector>

#include "model/trajectory.h"

namespace agrimap::agrisim {

// Poses are agrimap::Pose2 ([m], [m], [rad]) in the map frame.

struct Twist2 {
  double v = 0, w = 0;  // [m/s] forward, [rad/s] yaw rate
};

// A path of straight segments and arcs traversed at constant speed.
class Path {
 public:
  // Passes along y = aisles[i] between x_start and x_end, alternating direction, joined by
  // half circles; starts at (x_start, aisles[0]) heading +x.
  static Path boustrophedon(const std::vector<double>& aisles, double x_start, double x_end);
  double length() const;     // [m]
  Pose2 at(double s) const;  // pose at arc length s [m], clamped to the ends

 private:
  struct Piece {
    Pose2 start;
    double length;     // [m]
    double curvature;  // [1/m], 0 for straight pieces
  };
  std::vector<Piece> pieces_;
};

struct OdometryModel {
  double left_scale_error = 0.004;    // relative wheel radius error, left
  double right_scale_error = -0.002;  // relative wheel radius error, right
  double half_axle = 0.3;             // [m]
  double slip_noise = 0.03;           // std of relative speed noise per wheel, times speed
  double rate = 50.0;                 // [Hz]
};

struct OdomSample {
  double stamp;  // [s]
  Pose2 pose;    // integrated in the odom frame (starts at the true start pose)
  Twist2 twist;  // measured
};

struct TruthSample {
  double stamp;  // [s]
  Pose2 pose;    // true, map frame
};

// Samples the true motion and the odometry at `model.rate` over the whole path.
void simulate_motion(const Path& path, double speed, const OdometryModel& model, std::uint64_t seed,
                     std::vector<TruthSample>* truth, std::vector<OdomSample>* odom);

}  // namespace agrimap::agrisim
