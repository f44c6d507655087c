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

int plugins_command(bool json);
int eval_traj_command(const EvalTrajOptions& options);
int info_command(const std::string& path, bool json);
int run_command(const RunOptions& options);

// One warning line on stderr per plugin that failed to load (path and reason).
void warn_plugin_failures(const pipeline::PluginRegistry& registry);

// One-line error on stderr: "agrimap-cli: error: <message>".
void print_error(const std::string& message);

}  // namespace agrimap::cli
