// agrimap-cli: the headless face of agrimap. Links core and loads plugins; no widgets, no
// display.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.h"
#include "pipeline/version.h"

int main(int argc, char** argv) {
  using namespace agrimap::cli;
  CLI::App app{"agrimap-cli: run agrimap's mapping pipelines headless"};
  app.set_version_flag("--version", std::string("agrimap-cli ") + agrimap::kVersion);
  app.require_subcommand(1);

  bool plugins_json = false;
  auto* plugins = app.add_subcommand("plugins", "List the plugins, pipelines and parameters");
  plugins->add_flag("--json", plugins_json, "Machine-readable output");

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a pipeline on a file or a project headless");
  run_cmd->add_option("project", run.project, "Project file (.json)");
  run_cmd->add_option("--pipeline", run.pipeline, "Pipeline id (see `plugins`)");
  run_cmd->add_option("--input", run.input, "Input file (PCD, PLY, KITTI .bin, ...)");
  run_cmd->add_option("--set", run.sets, "Parameter override key=value (repeatable)");
  run_cmd->add_option("--stream", run.streams, "Input binding input=stream (repeatable)");
  run_cmd->add_option("--out", run.out, "Output folder for products and report.json")->required();
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress on stderr");

  std::string info_path;
  bool info_json = false;
  auto* info = app.add_subcommand("info", "Describe a recording: format, streams, counts, rates");
  info->add_option("file", info_path, "Recording (.bag .pcd .ply .bin .las .log.gz .dat)")
      ->required();
  info->add_flag("--json", info_json, "Machine-readable output");

  EvalTrajOptions traj;
  auto* eval_cmd = app.add_subcommand("eval", "Measure results against references");
  eval_cmd->require_subcommand(1);
  auto* traj_cmd = eval_cmd->add_subcommand("traj", "APE and RPE of a trajectory (TUM files)");
  traj_cmd->add_option("--ref", traj.ref, "Reference trajectory (TUM)")->required();
  traj_cmd->add_option("--est", traj.est, "Estimated trajectory (TUM)")->required();
  traj_cmd->add_option("--align", traj.align, "none, origin, se2, se3 or sim3");
  traj_cmd->add_option("--delta", traj.delta, "RPE pair spacing");
  traj_cmd->add_option("--delta-unit", traj.delta_unit, "frames or m");
  traj_cmd->add_option("--max-diff", traj.max_diff, "Stamp association tolerance [s]");
  traj_cmd->add_flag("--json", traj.json, "Machine-readable output");

  RunOptions sim;
  std::string scene;
  auto* sim_cmd = app.add_subcommand("simulate", "Simulate a scene (agrisim) into a recording");
  sim_cmd->add_option("scene", scene, "Scene id: greenhouse, ...")->required();
  sim_cmd->add_option("--set", sim.sets, "Parameter override key=value (repeatable)");
  sim_cmd->add_option("--out", sim.out, "Output folder")->required();
  sim_cmd->add_flag("--quiet,-q", sim.quiet, "No progress on stderr");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (*plugins) return plugins_command(plugins_json);
  if (*info) return info_command(info_path, info_json);
  if (*traj_cmd) return eval_traj_command(traj);
  if (*run_cmd) return run_command(run);
  if (*sim_cmd) {
    sim.pipeline = "agrisim_" + scene;
    return run_command(sim);
  }
  return 2;
}
