// Motion deskew with wheel odometry (paper formulas 5-6b): every point is moved from the base
// frame at its firing time into the base frame at the sweep's first point.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/odometry.h"
#include "model/trajectory.h"

namespace agrimap::afpcp {

// Planar odometry poses T_odom_base in stamp order, linearly interpolated in time.
class OdometryTrack {
 public:
  OdometryTrack() = default;
  // Sorts by stamp; keeps x, y and the yaw of each message.
  explicit OdometryTrack(std::vector<Odometry> messages);
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  // True when there is a sample at or before t0 and one at or after t1 [s].
  bool covers(double t0, double t1) const;
  // T_odom_base at `stamp` [s]: linear in x, y and (shortest-arc) yaw between the samples
  // around it, extrapolated linearly from the two nearest outside; nullopt with < 1 sample.
  std::optional<Pose2> at(double stamp) const;

 private:
  std::vector<double> stamps_;
  std::vector<Pose2> samples_;
};

// What deskew did.
struct DeskewResult {
  Cloud cloud;             // in the base frame at the sweep start
  bool covered = false;    // odometry covered [t_start, t_end]
  bool applied = false;    // points were moved (false: no usable odometry)
  double max_shift = 0.0;  // [m] largest point displacement
  std::string warning;     // non-empty when odometry did not cover the sweep
};

// The deskew stage's options.
struct DeskewOptions {
  bool enabled = true;     // undo the motion during the sweep with wheel odometry
  double scan_time = 0.1;  // [s] duration of one sweep; odometry must cover it
};

// Formulas 5-6b. `cloud_base`: points in the base frame at their firing time, `time` [s] since
// `sweep_start` [s]. For point i with pose (R_i, l_i) = odometry at sweep_start + time_i:
// o = R_i p + l_i (5, 6a, 7a) in the odometry frame, then p' = R_0^-1 o - R_0^-1 l_0 (6b) in the
// frame of the first point (time 0). z is unchanged (planar motion).
DeskewResult deskew_cloud(const Cloud& cloud_base, double sweep_start, double scan_time,
                          const OdometryTrack& odometry);

}  // namespace agrimap::afpcp
