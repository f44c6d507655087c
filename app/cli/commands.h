// The subcommands of agrimap-cli. Each file declares its own flags with add_*_command() and
// returns what to run when it is chosen; main.cpp only registers them. Every command returns
// the process exit code: 0 success, 1 failure of the work, 2 bad usage or input, 130
// cancelled (Ctrl-C).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/registry.h"
#include "run/run_spec.h"

namespace CLI {
class App;
}

namespace agrimap::cli {

// A registered subcommand: its CLI11 node and the command to run once it was parsed.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Subcommand add_plugins_command(CLI::App& app);
Subcommand add_run_command(CLI::App& app);
Subcommand add_info_command(CLI::App& app);
// `eval` and its subcommands traj, map, lanes and ground (one file each).
std::vector<Subcommand> add_eval_commands(CLI::App& app);
Subcommand add_eval_traj_command(CLI::App& parent);
Subcommand add_eval_map_command(CLI::App& parent);
Subcommand add_eval_lanes_command(CLI::App& parent);
Subcommand add_eval_ground_command(CLI::App& parent);
Subcommand add_simulate_command(CLI::App& app);
Subcommand add_check_command(CLI::App& app);  // check_command.cpp: the CI gate
Subcommand add_sweep_command(CLI::App& app);  // sweep_command.cpp: parameter sweeps

// What `run` and `simulate` execute.
struct RunOptions {
  std::string project;  // project file, or "" with pipeline + input
  std::string pipeline;
  std::string input;                 // with a project: replaces the project's (first) input
  std::string preset;                // a preset of the pipeline, applied before `sets`
  std::vector<std::string> sets;     // key=value overrides
  std::vector<std::string> streams;  // input=stream choices
  std::vector<std::string> formats;  // FORMAT / PRODUCT.FORMAT; given: replace the project's
  std::string out;
  std::string save_project;  // write the run as a project file here (after a finished run)
  bool quiet = false;
};
int run_command(const RunOptions& options);

// run::open_project() with the pipelines and presets of `registry`.
Expected<run::RunSpec> open_project_file(const std::string& path,
                                         const pipeline::PluginRegistry& registry);

// One warning line on stderr per plugin that failed to load (path and reason).
void warn_plugin_failures(const pipeline::PluginRegistry& registry);

// One-line error on stderr: "agrimap-cli: error: <message>".
void print_error(const std::string& message);

}  // namespace agrimap::cli
