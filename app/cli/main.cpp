// agrimap-cli: the headless face of agrimap. Links core and loads plugins; no widgets, no
// display. Each subcommand declares its flags in its own file; this file only registers them.
#include <CLI/CLI.hpp>

#include "commands.h"
#include "pipeline/version.h"

int main(int argc, char** argv) {
  using namespace agrimap::cli;
  CLI::App app{"agrimap-cli: run agrimap's mapping pipelines headless"};
  app.set_version_flag("--version", std::string("agrimap-cli ") + agrimap::kVersion);
  app.require_subcommand(1);

  std::vector<Subcommand> commands{add_plugins_command(app), add_run_command(app),
                                   add_info_command(app)};
  for (auto& c : add_eval_commands(app)) commands.push_back(std::move(c));
  commands.push_back(add_simulate_command(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (const auto& c : commands) {
    if (*c.app) return c.run();
  }
  return 2;
}
