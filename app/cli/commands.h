// The subcommands of agrimap-cli. Each returns the process exit code: 0 success, 1 failure
// of the work, 2 bad usage or input, 130 cancelled (Ctrl-C).
#pragma once

#include <string>
#include <vector>

#include "pipeline/registry.h"

namespace agrimap::cli {

struct RunOptions {
  std::string project;  // project file, or "" with pipeline + input
  std::string pipeline;
  std::string input;
  std::vector<std::string> sets;     // key=value overrides
  std::vector<std::string> streams;  // input=stream choices
  std::string out;
  std::string save_project;  // write the run as a project file here (after a finished run)
  bool quiet = false;
};

struct EvalTrajOptions {
  std::string ref, est;        // TUM files
  std::string align = "none";  // none | origin | se2 | se3 | sim3
  double delta = 1.0;          // RPE spacing
  std::string delta_unit = "frames";
  double max_diff = 0.01;  // [s] stamp association tolerance
  bool json = false;
};

// `eval map`: a map against a label raster and/or crop-row polygons.
struct EvalMapOptions {
  std::string map;                     // Nav2 .yaml or GeoTIFF
  std::string labels;                  // label raster (GeoTIFF), optional
  std::string label_codes;             // "code=class,...", empty: 1..5 drivable..obstacle
  std::string unknown = "exclude";     // exclude | drivable | non_drivable
  int occupied_threshold = 65;         // [%]
  std::string rows;                    // GeoJSON with row polygons, optional
  std::vector<std::string> row_flags;  // "x,y x,y x,y ..." each
  double bin_width = 0.0;              // [m] 0: the map resolution
  bool json = false;
};

// `eval lanes`: a path against reference lanes (MAE, RMSE) and a label mask (rAoC).
struct EvalLanesOptions {
  std::string path;    // GeoJSON lines, CSV x,y or TUM
  std::string ref;     // GeoJSON reference centre lanes, optional
  std::string labels;  // label raster for rAoC, optional
  std::string label_codes;
  double tool_width = 0.0;  // [m] rAoC tool (disc) diameter
  double raoc_resolution = 0.02;
  bool outside_collides = false;
  double spacing = 0.10;       // [m]
  double max_distance = -1.0;  // [m] < 0: no limit
  bool json = false;
};

// `eval ground`: per-point predicted against true ground labels.
struct EvalGroundOptions {
  std::string pred, truth;              // LAS / PCD / PLY; truth defaults to pred
  std::string pred_field, truth_field;  // PCD/PLY field; default label (LAS: classification)
  std::vector<int> ground_classes;      // default {2} for LAS, {1} otherwise
  bool json = false;
};

int plugins_command(bool json);
int eval_map_command(const EvalMapOptions& options);
int eval_lanes_command(const EvalLanesOptions& options);
int eval_ground_command(const EvalGroundOptions& options);
int eval_traj_command(const EvalTrajOptions& options);
int info_command(const std::string& path, bool json);
int run_command(const RunOptions& options);

// One warning line on stderr per plugin that failed to load (path and reason).
void warn_plugin_failures(const pipeline::PluginRegistry& registry);

// One-line error on stderr: "agrimap-cli: error: <message>".
void print_error(const std::string& message);

}  // namespace agrimap::cli
