// `agrimap-cli eval traj`: APE and RPE of an estimated trajectory against a reference, with
// the same numbers as core/eval (evo's definitions).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

#include "commands.h"
#include "eval/trajectory.h"
#include "eval_inputs.h"

namespace agrimap::cli {
namespace {

struct EvalTrajOptions {
  std::string ref, est;        // TUM files
  std::string align = "none";  // none | origin | se2 | se3 | sim3
  double delta = 1.0;          // RPE spacing
  std::string delta_unit = "frames";
  double max_diff = 0.01;  // [s] stamp association tolerance
  bool json = false;
};

void print_stats(const char* what, const char* unit, const eval::Statistics& s) {
  std::printf("%-18s max %.4f  mean %.4f  median %.4f  rmse %.4f  std %.4f  min %.4f %s (n=%zu)\n",
              what, s.max, s.mean, s.median, s.rmse, s.std, s.min, unit, s.count);
}

int eval_traj_command(const EvalTrajOptions& o) {
  auto ref = read_tum(o.ref);
  if (!ref.ok()) return print_error(ref.error()), 2;
  auto est = read_tum(o.est);
  if (!est.ok()) return print_error(est.error()), 2;
  auto align = eval::parse_alignment(o.align);
  if (!align.ok()) return print_error("--align: " + align.error()), 2;
  auto unit = eval::parse_delta_unit(o.delta_unit);
  if (!unit.ok()) return print_error("--delta-unit: " + unit.error()), 2;

  eval::ApeOptions ape_opt;
  ape_opt.alignment = *align;
  ape_opt.association.max_diff = o.max_diff;
  auto ape = eval::compute_ape(*ref, *est, ape_opt);
  if (!ape.ok()) return print_error(ape.error()), 1;
  eval::RpeOptions rpe_opt;
  rpe_opt.alignment = *align;
  rpe_opt.association.max_diff = o.max_diff;
  rpe_opt.delta = o.delta;
  rpe_opt.delta_unit = *unit;
  auto rpe = eval::compute_rpe(*ref, *est, rpe_opt);
  if (!rpe.ok()) return print_error(rpe.error()), 1;

  if (o.json) {
    nlohmann::json warnings = ape->warnings;
    for (const auto& w : rpe->warnings) warnings.push_back(w);
    std::cout << nlohmann::json{{"reference", o.ref},
                                {"estimate", o.est},
                                {"alignment", o.align},
                                {"associated", ape->associated},
                                {"ape",
                                 {{"translation_m", stats_json(ape->translation)},
                                  {"rotation_deg", stats_json(ape->rotation)}}},
                                {"rpe",
                                 {{"delta", o.delta},
                                  {"delta_unit", eval::to_string(*unit)},
                                  {"translation_m", stats_json(rpe->translation)},
                                  {"rotation_deg", stats_json(rpe->rotation)}}},
                                {"warnings", warnings}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("%zu poses associated, alignment %s\n", ape->associated, o.align.c_str());
  print_stats("APE translation", "m", ape->translation);
  print_stats("APE rotation", "deg", ape->rotation);
  print_stats("RPE translation", "m", rpe->translation);
  print_stats("RPE rotation", "deg", rpe->rotation);
  print_warnings(ape->warnings);
  return 0;
}

}  // namespace

Subcommand add_eval_traj_command(CLI::App& parent) {
  auto traj = std::make_shared<EvalTrajOptions>();
  auto* cmd = parent.add_subcommand("traj", "APE and RPE of a trajectory (TUM files)");
  cmd->add_option("--ref", traj->ref, "Reference trajectory (TUM)")->required();
  cmd->add_option("--est", traj->est, "Estimated trajectory (TUM)")->required();
  cmd->add_option("--align", traj->align, "none, origin, se2, se3 or sim3");
  cmd->add_option("--delta", traj->delta, "RPE pair spacing");
  cmd->add_option("--delta-unit", traj->delta_unit, "frames or m");
  cmd->add_option("--max-diff", traj->max_diff, "Stamp association tolerance [s]");
  cmd->add_flag("--json", traj->json, "Machine-readable output");
  return {cmd, [traj] { return eval_traj_command(*traj); }};
}

std::vector<Subcommand> add_eval_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Measure results against references");
  cmd->require_subcommand(1);
  return {add_eval_traj_command(*cmd), add_eval_map_command(*cmd), add_eval_lanes_command(*cmd),
          add_eval_ground_command(*cmd)};
}

}  // namespace agrimap::cli
