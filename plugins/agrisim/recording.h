// What a simulated robot run produces, and how it is written: a ROS 1 bag, the true
// trajectory as TUM and the scene description as JSON, all written atomically.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "io/ros1/rosbag_writer.h"
#include "model/trajectory.h"
#include "motion.h"
#include "pipeline/exportable.h"
#include "pipeline/param_table.h"

namespace agrisim {

struct SimRecording {
  std::string bag_name;  // e.g. "greenhouse.bag"
  agrimap::io::Ros1BagContent bag;
  agrimap::Trajectory truth;   // base_link in map
  nlohmann::json description;  // scene, sensor, geometry used by the evaluations
};

// Parameters every simulated robot run has: wheel-odometry errors, seed, bag compression.
struct RobotSimParams {
  double odom_left_error;   // relative radius error of the left wheel
  double odom_right_error;  // relative radius error of the right wheel
  double odom_slip;         // relative speed noise per wheel
  int seed;                 // same seed, same bytes
  std::string compression;  // none | lz4 | bz2
};

// A parameter of an agrisim pipeline; all are read by its single step "simulate".
agrimap::pipeline::ParamSpec sim_param(const char* key, const char* label, double lo, double hi,
                                       const char* unit, const char* help);

// Declares the RobotSimParams fields of a scene's Config (which derives from it).
template <class Config>
void add_robot_params(agrimap::pipeline::ParamTable<Config>& t, double left, double right,
                      double slip) {
  t.add_double(sim_param("odom_left_error", "Left wheel error", -0.1, 0.1, "",
                         "Relative radius error of the left wheel."),
               &Config::odom_left_error, left);
  t.add_double(sim_param("odom_right_error", "Right wheel error", -0.1, 0.1, "",
                         "Relative radius error of the right wheel."),
               &Config::odom_right_error, right);
  t.add_double(sim_param("odom_slip", "Wheel slip", 0, 0.5, "", "Relative speed noise per wheel."),
               &Config::odom_slip, slip);
  t.add_int(sim_param("seed", "Seed", 0, 2147483647, "", "Same seed, same bytes."), &Config::seed,
            1);
  t.add_enum({"compression",
              "Bag compression",
              {},
              {},
              {},
              {},
              "",
              "Chunk compression.",
              {},
              {"simulate"}},
             &Config::compression, "lz4", {"none", "lz4", "bz2"});
}

// The wheel-odometry model with the run's wheel errors (other figures as OdometryModel's).
OdometryModel odometry_model(const RobotSimParams& params);

// "none", "lz4" or "bz2" (the choices of every agrisim `compression` parameter).
agrimap::io::BagCompression parse_compression(const std::string& name);

// Adds the true trajectory (map -> base_link), the wheel odometry on /odom and its TF
// (odom -> base_link) for samples up to `duration` [s], stamped t0 + sample time.
void add_motion(const std::vector<TruthSample>& truth, const std::vector<OdomSample>& odom,
                double t0, double duration, SimRecording* recording);

// T of a planar pose at height z [m].
Eigen::Isometry3d planar(double x, double y, double yaw, double z = 0.0);

// Wraps a recording as an exportable product.
agrimap::pipeline::ExportablePtr make_exportable(SimRecording recording,
                                                 agrimap::io::BagCompression compression);

}  // namespace agrisim
