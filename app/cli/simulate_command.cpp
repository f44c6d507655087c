// `agrimap-cli simulate SCENE`: runs the agrisim pipeline of a scene (no input file) through
// the same path as `run --pipeline agrisim_SCENE`.
#include <CLI/CLI.hpp>

#include "commands.h"

namespace agrimap::cli {

Subcommand add_simulate_command(CLI::App& app) {
  struct Options {
    RunOptions run;
    std::string scene;
  };
  auto sim = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a scene (agrisim) into a recording");
  cmd->add_option("scene", sim->scene, "Scene id: greenhouse, ...")->required();
  cmd->add_option("--set", sim->run.sets, "Parameter override key=value (repeatable)");
  cmd->add_option("--out", sim->run.out, "Output folder")->required();
  cmd->add_flag("--quiet,-q", sim->run.quiet, "No progress on stderr");
  return {cmd, [sim] {
            RunOptions run = sim->run;
            run.pipeline = "agrisim_" + sim->scene;
            return run_command(run);
          }};
}

}  // namespace agrimap::cli
