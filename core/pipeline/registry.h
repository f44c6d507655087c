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
  // What the programs load: the plugins (and their presets) of default_plugin_dir(), then those
  // of each folder in $AGRIMAP_PLUGIN_PATH (plugin_path_dirs()), then the user's presets
  // (user_preset_dir()). A relative entry of the path is a failure, never loaded.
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

// The shipped plugins: <exe>/../lib/agrimap/plugins, found from the running executable
// (/proc/self/exe), so the build tree (build/bin) and an installed tree (/usr/bin) both work.
// Never relative to the working directory: empty when the executable cannot be located.
std::string default_plugin_dir();

// The folders of a PATH-style list (':'-separated, as $AGRIMAP_PLUGIN_PATH): absolute ones in
// order; relative or empty entries (which would name the working directory) go to `rejected`.
struct PluginPath {
  std::vector<std::string> dirs;
  std::vector<std::string> rejected;
};
PluginPath plugin_path_dirs(const std::string& list);

}  // namespace agrimap::pipeline
