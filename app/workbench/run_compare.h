// The A/B comparison of the Inspector: two kept runs on the same data (e.g. afpcp against
// its control group cartographer2d) and their figures side by side. With a reference
// trajectory (a TUM file, e.g. the simulator's ground_truth.tum) the figures include the
// absolute and relative pose errors of core/eval, as `agrimap-cli eval-traj` computes them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "model/cloud.h"
#include "model/trajectory.h"

namespace agrimap::workbench {

struct KeptRun {
  std::string pipeline_id;
  std::string label;  // the pipeline's label
  std::size_t frames = 0;
  std::shared_ptr<const Trajectory> trajectory;  // nullptr: the run made none
  std::shared_ptr<const Cloud> map_cloud;        // the accumulated map at keeping time
};

// The figures of one run, empty optionals where they cannot be computed.
struct RunFigures {
  std::size_t frames = 0, poses = 0;
  std::optional<double> path_length;        // [m]
  std::optional<double> ape_rmse, ape_max;  // [m], SE(3)-aligned to the reference
  std::optional<double> rpe_rmse;           // [m] per frame (delta = 1 frame)
  std::optional<double> rpe_rot_rmse;       // [deg] per frame
  std::string error;                        // why the errors are missing
};

// `reference` may be null (no ground truth): only the run's own figures then.
RunFigures compute_figures(const KeptRun& run, const Trajectory* reference);

}  // namespace agrimap::workbench
