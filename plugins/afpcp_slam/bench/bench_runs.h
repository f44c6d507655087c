// Building blocks of the AF-PCP benchmark driver: simulate an agrisim greenhouse recording,
// run one afpcp_slam pipeline on a dataset in process, read a dataset's odometry or reference
// poses as a trajectory, draw an occupancy grid as a PNG, and time an `agrimap-cli run` child
// on one core with its peak memory.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/occupancy_grid.h"
#include "model/trajectory.h"
#include "pipeline/pipeline.h"

namespace agrimap::afpcp::bench {

// Writes an agrisim greenhouse recording (greenhouse.bag, ground_truth.tum, scene JSON) into
// `dir` with the simulator parameters `params` (e.g. lad, speed, duration).
Status simulate_greenhouse(const std::string& dir, const pipeline::ParamValues& params);

// What one pipeline run produced.
struct RunOutput {
  Trajectory trajectory;
  OccupancyGrid map;
  double wall = 0.0;       // [s] Session::run
  double data_time = 0.0;  // [s] last minus first frame stamp
  std::size_t frames = 0;  // frames processed
  std::vector<std::string> warnings;
  std::map<std::string, double> step_seconds;  // total per step
  std::map<std::string, double> metrics;       // the report's, "<step>.<name>"
};

// Runs `pipeline_def` on the dataset at `input` with `params` over the defaults.
Expected<RunOutput> run_pipeline(const std::shared_ptr<const pipeline::PipelineDef>& pipeline_def,
                                 const std::string& input, const pipeline::ParamValues& params);

// The dataset's `stream` as a trajectory: Odometry messages or StampedPose2 reference poses.
Expected<Trajectory> read_poses(const std::string& input, const std::string& stream);

// The grid as an 8-bit PNG in map_server's trinary colours (free 254, occupied 0, unknown
// 205; thresholds 0.196 / 0.65), north up, with `path` drawn in grey when given.
Status write_map_png(const OccupancyGrid& grid, const std::string& path,
                     const Trajectory* trajectory = nullptr);

// Counts of the grid's cells in the trinary classes.
struct TrinaryCounts {
  std::size_t free = 0, occupied = 0, unknown = 0;
};
TrinaryCounts trinary_counts(const OccupancyGrid& grid);

// A child process `argv` pinned to CPU 0: wall time and peak resident memory (getrusage).
struct ChildRun {
  int exit_code = -1;
  double wall = 0.0;        // [s]
  double cpu = 0.0;         // [s] user + system
  double max_rss_mb = 0.0;  // [MB]
};
Expected<ChildRun> run_child_on_one_core(const std::vector<std::string>& argv);

}  // namespace agrimap::afpcp::bench
