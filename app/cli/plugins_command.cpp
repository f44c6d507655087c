#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>

#include "commands.h"
#include "pipeline/param_json.h"
#include "pipeline/registry.h"
#include "pipeline/version.h"

namespace agrimap::cli {
namespace {

int plugins_command(bool json) {
  pipeline::PluginRegistry registry;
  const std::string dir = pipeline::default_plugin_dir();
  registry.load_installed();
  if (json) {
    nlohmann::json plugins = nlohmann::json::array();
    for (const auto& e : registry.plugins()) {
      auto j = pipeline::plugin_to_json(e.info, e.pipelines);
      j["path"] = e.path;
      for (auto& p : j["pipelines"]) {
        p["presets"] = nlohmann::json::array();
        for (const auto* preset : registry.presets(p["id"].get<std::string>())) {
          p["presets"].push_back({{"name", preset->name},
                                  {"description", preset->description},
                                  {"file", preset->file},
                                  {"user", preset->user},
                                  {"parameters", pipeline::values_to_json(preset->values)}});
        }
      }
      plugins.push_back(j);
    }
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& f : registry.failures()) {
      failures.push_back({{"path", f.path}, {"reason", f.reason}});
    }
    std::cout << nlohmann::json{{"agrimap_version", kVersion},
                                {"plugin_dir", dir},
                                {"plugins", plugins},
                                {"failures", failures}}
                     .dump(2)
              << "\n";
  } else {
    for (const auto& e : registry.plugins()) {
      std::cout << e.info.id << " " << e.info.version << "  " << e.info.display_name << "\n";
      for (const auto& p : e.pipelines) {
        std::cout << "  pipeline " << p->id << " (" << p->steps.size() << " steps, "
                  << p->params.size() << " parameters)\n";
        for (const auto* preset : registry.presets(p->id)) {
          std::cout << "    preset " << preset->name << (preset->user ? " (user)" : "") << "\n";
        }
      }
    }
    warn_plugin_failures(registry);
  }
  return 0;
}

}  // namespace

Subcommand add_plugins_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("plugins", "List the plugins, pipelines and parameters");
  cmd->add_flag("--json", *json, "Machine-readable output");
  return {cmd, [json] { return plugins_command(*json); }};
}

void warn_plugin_failures(const pipeline::PluginRegistry& registry) {
  for (const auto& f : registry.failures()) {
    const bool preset = f.path.size() > 5 && f.path.compare(f.path.size() - 5, 5, ".json") == 0;
    std::cerr << "agrimap-cli: warning: " << (preset ? "preset " : "plugin ") << f.path
              << " not loaded: " << f.reason << "\n";
  }
}

void print_error(const std::string& message) {
  std::cerr << "agrimap-cli: error: " << message << "\n";
}

}  // namespace agrimap::cli
