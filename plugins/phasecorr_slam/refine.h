// The optional refinement of each phase-correlation pose against a local map (issue 16's
// "correlative/Ceres refinement against the growing map"): the last `window` scans of the track
// drawn into a probability grid at their poses, the current scan matched against it with afpcp's
// Ceres matcher (optionally after its correlative search), held near the phase-correlation
// pose by the matcher's translation and rotation weights.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "config.h"
#include "track.h"

namespace agrimap::phasecorr {

// Outcome of one refinement, in the map frame [m, rad].
struct Refined {
  Pose2 pose;            // T_map_sensor after the refinement (the input when not run)
  bool refined = false;  // a local map was there and the matcher gave a finite pose
  double score = 0.0;    // mean map probability of the scan at `pose`, in [0, 1]
  int scans = 0;         // scans drawn into the local map
};

// `points` (sensor frame [m]) at `initial` (T_map_sensor) matched against the scans of `last`
// and its predecessors; returns `initial` unrefined when there is nothing to match.
Refined refine_pose(const TrackPtr& last, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& initial, const RefinementOptions& options);

}  // namespace agrimap::phasecorr
