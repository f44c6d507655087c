// Finds plugin shared libraries in a directory, checks their API version and keeps them
// loaded. A plugin that fails to load is recorded with its path and reason; the rest work.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/plugin_api.h"
#include "pipeline/preset.h"

namespace agrimap::pipeline {

struct LoadFailure {
  std::string path;
  std::string reason;
};

class PluginRegistry {
 public:
  PluginRegistry() = default;
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads every `*.so` in `dir` (sorted by name, so the order is stable), then the shipped
  // presets in `dir/presets/`. Returns the number of plugins loaded; failures are appended to
  // failures().
  std::size_t load_directory(const std::string& dir);
  // Loads every `*.json` preset in `dir` (sorted by name) for the pipelines loaded so far; a
  // missing folder is no failure. A preset that does not parse, or whose name its pipeline
  // already has, is a failure with its path and reason. Returns the number loaded.
  std::size_t load_presets(const std::string& dir, bool user);
  // What the programs load: the plugins (and their presets) of default_plugin_dir(), then the
  // user's presets (user_preset_dir()).
  void load_installed();
  // Loads one plugin file; false (and a recorded failure) when it cannot be used.
  bool load_file(const std::string& path);
  // Registers a plugin object linked into the program (tests, static builds).
  void add(std::unique_ptr<Plugin> plugin, std::string origin = "built-in");

  struct Entry {
    PluginInfo info;
    std::string path;
    std::vector<std::shared_ptr<const PipelineDef>> pipelines;
  };
  const std::vector<Entry>& plugins() const { return entries_; }
  const std::vector<LoadFailure>& failures() const { return failures_; }
  std::shared_ptr<const PipelineDef> find_pipeline(const std::string& id) const;
  std::vector<std::string> pipeline_ids() const;
  // The presets of a pipeline, shipped first, each group by name.
  std::vector<const Preset*> presets(const std::string& pipeline_id) const;
  const Preset* find_preset(const std::string& pipeline_id, const std::string& name) const;

 private:
  std::vector<Entry> entries_;
  std::vector<LoadFailure> failures_;
  std::deque<Preset> presets_;  // deque: pointers handed out stay valid
  std::vector<std::unique_ptr<Plugin>> objects_;
  std::vector<void*> handles_;  // dlopen handles, closed after the objects are destroyed
};

// The directory agrimap looks in: $AGRIMAP_PLUGIN_PATH if set, else <exe>/../lib/agrimap/plugins.
std::string default_plugin_dir();

}  // namespace agrimap::pipeline
