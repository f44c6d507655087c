// The registry's presets: shipped ones from the plugin folder, the user's from their folder.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "pipeline/registry.h"

namespace agrimap::pipeline {

namespace fs = std::filesystem;

std::size_t PluginRegistry::load_presets(const std::string& dir, bool user) {
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return 0;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  auto lookup = [this](const std::string& id) { return find_pipeline(id); };
  std::size_t n = 0;
  for (const auto& f : files) {
    auto preset = load_preset(f, lookup);
    if (!preset.ok()) {
      failures_.push_back({f, preset.error()});
      continue;
    }
    if (const Preset* had = find_preset(preset->pipeline_id, preset->name)) {
      failures_.push_back({f, "preset '" + preset->name + "' of pipeline '" + preset->pipeline_id +
                                  "' is already defined in " + had->file});
      continue;
    }
    preset->user = user;
    presets_.push_back(std::move(*preset));
    ++n;
  }
  return n;
}

void PluginRegistry::load_installed() {
  const std::string shipped = default_plugin_dir();
  if (shipped.empty()) {
    failures_.push_back(
        {"/proc/self/exe", "cannot locate the agrimap executable, so not its plugin folder"});
  } else {
    load_directory(shipped);
  }
  const char* env = std::getenv("AGRIMAP_PLUGIN_PATH");
  const PluginPath path = plugin_path_dirs(env ? env : "");
  for (const auto& dir : path.dirs) load_directory(dir);
  for (const auto& entry : path.rejected) {
    failures_.push_back({entry.empty() ? "(empty entry)" : entry,
                         "AGRIMAP_PLUGIN_PATH entries must be absolute folders: agrimap never "
                         "loads plugins from the working directory"});
  }
  load_presets(user_preset_dir(), true);
}

std::vector<const Preset*> PluginRegistry::presets(const std::string& pipeline_id) const {
  std::vector<const Preset*> out;
  for (const auto& p : presets_) {
    if (p.pipeline_id == pipeline_id) out.push_back(&p);
  }
  std::stable_sort(out.begin(), out.end(), [](const Preset* a, const Preset* b) {
    return a->user != b->user ? !a->user : a->name < b->name;
  });
  return out;
}

const Preset* PluginRegistry::find_preset(const std::string& pipeline_id,
                                          const std::string& name) const {
  for (const auto& p : presets_) {
    if (p.pipeline_id == pipeline_id && p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace agrimap::pipeline
