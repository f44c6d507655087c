// The odometry and mapping state machines of Sec. 2.5-2.6, free of the pipeline: sweep to
// sweep stalk tracking with instance ids (Algorithm 1) and, every few sweeps, registration
// against a local map of stalk lines in the world frame.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "model/point_types.h"
#include "registration.h"

namespace agrimap::maize {

struct OdometryOptions {
  double sensor_height = 1.2;  // [m] LiDAR above the base origin (the level frame's offset)
  int window = 5;              // sweeps a stalk stays matchable after it was last segmented
  AssociationOptions association;
  RegistrationOptions registration;
};

// What odometry keeps from sweep to sweep.
struct OdometryState {
  int frame = 0;
  Eigen::Isometry3d T_world_level = Eigen::Isometry3d::Identity();  // odometry pose
  Eigen::Isometry3d last_delta = Eigen::Isometry3d::Identity();     // constant-velocity prior
  // Stalks of the last `window` sweeps in the world frame (lines only), with their ids and
  // the sweep each was last segmented in.
  std::vector<StalkFeature> recent;
  std::vector<int> last_seen;
  std::shared_ptr<const GroundResult> ground;  // the previous sweep's
  int next_id = 1;
  std::map<int, int> seen;  // instance id -> sweeps it was matched in (+1 when created)
  // Table 5 counts: stalks matched, matched to the same plant (ground truth), matches with a
  // known plant on both sides.
  long matched = 0, correct = 0, labelled = 0, sweeps = 0, stalks = 0;
  long matchable = 0;  // stalks whose plant was also segmented in the previous sweep
  std::optional<Eigen::Isometry3d> last_wheel;  // T_odom_base of the previous sweep, if any
  PriorStretch prior_stretch;                   // sweeps that kept the motion prior
};

// One sweep's features and the wheel-odometry motion since the previous sweep, if known.
struct Sweep {
  std::vector<StalkFeature> features;
  std::shared_ptr<const GroundResult> ground;
  std::vector<Eigen::Vector3d> ground_points;   // [m] level frame
  std::optional<Eigen::Isometry3d> odom_delta;  // T_prev_cur of the level frame
};

struct OdometryUpdate {
  std::shared_ptr<const OdometryState> state;
  RegistrationResult registration;
  std::vector<StalkFeature> tracked;  // the sweep's features with their instance ids
  int promoted = 0;                   // matched stalks seen before (landmarks, not candidates)
};

// `start`: the first sweep's level frame in the world (the LiDAR above the base's origin).
OdometryUpdate odometry_step(const OdometryState* prev, const Sweep& sweep,
                             const Eigen::Isometry3d& start, const OdometryOptions& o);

struct MappingOptions {
  double sensor_height = 1.2;  // [m] LiDAR above the base origin
  int every = 4;               // sweeps between map registrations (paper: 4)
  double map_radius = 12.0;    // [m] landmarks nearer than this to the LiDAR are matched
  double voxel = 0.05;         // [m] map-cloud voxel size
  AssociationOptions association;
  RegistrationOptions registration;
};

// A stalk of the map: its line in the world frame.
struct Landmark {
  Line line;
  double z_min = 0.0, z_max = 0.0;  // [m] world heights of its points
  int hits = 1;                     // sweeps merged into it
  std::uint32_t plant = 0;          // ground-truth plant id of its first sweep, 0 unknown
};

struct MapState {
  int frame = 0;
  int map_sweeps = 0;  // sweeps whose stalks were merged into the map
  Eigen::Isometry3d T_world_odom = Eigen::Isometry3d::Identity();  // correction of odometry
  std::vector<Landmark> landmarks;
  std::vector<std::pair<double, Eigen::Isometry3d>> poses;  // stamp, T_world_level
  std::vector<std::shared_ptr<const Cloud>> chunks;         // map cloud pieces, world frame
  std::shared_ptr<const GroundResult> key_ground;           // of the last mapped sweep
  Eigen::Isometry3d T_world_key = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_odom_last = Eigen::Isometry3d::Identity();  // the previous sweep's
};

struct MappingUpdate {
  std::shared_ptr<const MapState> state;
  Eigen::Isometry3d T_world_level = Eigen::Isometry3d::Identity();
  bool mapped = false;  // this sweep was registered against the map
  RegistrationResult registration;
};

// `cloud`: the sweep's non-ground points (level frame) for the map cloud.
MappingUpdate mapping_step(const MapState* prev, const Sweep& sweep,
                           const Eigen::Isometry3d& T_odom_level, double stamp, const Cloud& cloud,
                           const MappingOptions& o);

}  // namespace agrimap::maize
