// agrimap-cli: the headless face of agrimap. Links core and loads plugins; no widgets, no
// display. Each subcommand declares its flags in its own file; this file only registers them
// and turns CLI11's parse errors into the documented one-line errors and exit code 2.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

#include "commands.h"
#include "pipeline/suggest.h"
#include "pipeline/version.h"

namespace {

// "unknown subcommand 'X' (did you mean 'Y'?)" when the first word names no subcommand,
// else CLI11's own message.
std::string parse_message(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
  }
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      return "unknown subcommand '" + word + "'" + agrimap::pipeline::did_you_mean(word, names);
    }
  }
  return e.what();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace agrimap::cli;
  CLI::App app{"agrimap-cli: run agrimap's mapping pipelines headless"};
  app.set_version_flag("--version", std::string("agrimap-cli ") + agrimap::kVersion);
  app.require_subcommand(1);

  std::vector<Subcommand> commands{add_plugins_command(app), add_run_command(app),
                                   add_info_command(app)};
  for (auto& c : add_eval_commands(app)) commands.push_back(std::move(c));
  commands.push_back(add_simulate_command(app));
  commands.push_back(add_check_command(app));
  commands.push_back(add_sweep_command(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(parse_message(app, e, argc, argv));
    std::cerr << "Run 'agrimap-cli --help' (or 'agrimap-cli SUBCOMMAND --help') for usage.\n";
    return 2;
  }
  for (const auto& c : commands) {
    if (*c.app) return c.run();
  }
  return 2;
}
