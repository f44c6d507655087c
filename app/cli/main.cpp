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
  run_cmd->add_option("--save-project", run.save_project,
                      "Write the finished run as a project file (inputs with hashes)");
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

  EvalMapOptions map;
  auto* map_cmd = eval_cmd->add_subcommand(
      "map", "A map against a label raster (accuracy, mIoU, F1, F2, RMSE) and crop rows");
  map_cmd->add_option("--map", map.map, "Map: Nav2 .yaml (with its PGM) or GeoTIFF .tif")
      ->required();
  map_cmd->add_option("--labels", map.labels, "Label raster (GeoTIFF), codes 1..5 by default");
  map_cmd->add_option("--label-codes", map.label_codes,
                      "code=class,... (drivable crop_row crops other_vegetation obstacle)");
  map_cmd->add_option("--unknown", map.unknown,
                      "Unknown map cells: exclude, drivable or non_drivable");
  map_cmd->add_option("--occupied-threshold", map.occupied_threshold,
                      "Occupied when value >= this [%]");
  map_cmd->add_option("--rows", map.rows, "GeoJSON with one Polygon per crop row");
  map_cmd->add_option("--row", map.row_flags, "Row polygon \"x,y x,y x,y ...\" (repeatable)");
  map_cmd->add_option("--bin-width", map.bin_width, "Bin along the row [m]; 0: map resolution");
  map_cmd->add_flag("--json", map.json, "Machine-readable output");

  EvalLanesOptions lanes;
  auto* lanes_cmd = eval_cmd->add_subcommand(
      "lanes", "A path against reference lanes (MAE, RMSE) and a label raster (rAoC)");
  lanes_cmd->add_option("--path", lanes.path, "Path: GeoJSON lines, CSV with x,y or TUM")
      ->required();
  lanes_cmd->add_option("--ref", lanes.ref, "Reference centre lanes (GeoJSON lines, CSV, TUM)");
  lanes_cmd->add_option("--tool-width", lanes.tool_width, "rAoC tool diameter w [m]");
  lanes_cmd->add_option("--labels", lanes.labels, "Label raster for rAoC (GeoTIFF)");
  lanes_cmd->add_option("--label-codes", lanes.label_codes, "code=class,... as for eval map");
  lanes_cmd->add_option("--raoc-resolution", lanes.raoc_resolution, "rAoC raster cell [m]");
  lanes_cmd->add_flag("--outside-collides", lanes.outside_collides,
                      "Count area outside the labels as collision");
  lanes_cmd->add_option("--spacing", lanes.spacing, "Path sample spacing [m]");
  lanes_cmd->add_option("--max-distance", lanes.max_distance,
                        "Leave out samples farther from every lane [m]");
  lanes_cmd->add_flag("--json", lanes.json, "Machine-readable output");

  EvalGroundOptions ground;
  auto* ground_cmd = eval_cmd->add_subcommand(
      "ground", "Per-point ground labels against the truth (precision, recall, AP)");
  ground_cmd->add_option("--pred", ground.pred, "Predicted labels: .las, .pcd or .ply")->required();
  ground_cmd->add_option("--truth", ground.truth, "True labels (default: the --pred file)");
  ground_cmd->add_option("--pred-field", ground.pred_field, "PCD/PLY field (default label)");
  ground_cmd->add_option("--truth-field", ground.truth_field, "PCD/PLY field (default label)");
  ground_cmd
      ->add_option("--ground-class", ground.ground_classes,
                   "Ground class values (default 2 for LAS, 1 for PCD/PLY)")
      ->delimiter(',');
  ground_cmd->add_flag("--json", ground.json, "Machine-readable output");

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
  if (*map_cmd) return eval_map_command(map);
  if (*lanes_cmd) return eval_lanes_command(lanes);
  if (*ground_cmd) return eval_ground_command(ground);
  if (*run_cmd) return run_command(run);
  if (*sim_cmd) {
    sim.pipeline = "agrisim_" + scene;
    return run_command(sim);
  }
  return 2;
}
