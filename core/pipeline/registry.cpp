#include "pipeline/registry.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace agrimap::pipeline {

namespace fs = std::filesystem;

PluginRegistry::~PluginRegistry() {
  entries_.clear();
  objects_.clear();
  for (void* h : handles_) dlclose(h);
}

std::size_t PluginRegistry::load_directory(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    failures_.push_back({dir, "plugin directory does not exist"});
    return 0;
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".so") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::size_t n = 0;
  for (const auto& f : files) n += load_file(f) ? 1 : 0;
  load_presets((fs::path(dir) / "presets").string(), false);
  return n;
}

bool PluginRegistry::load_file(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* why = dlerror();
    failures_.push_back({path, why ? why : "dlopen failed"});
    return false;
  }
  using VersionFn = int (*)();
  using CreateFn = Plugin* (*)();
  auto version = reinterpret_cast<VersionFn>(dlsym(h, "agrimap_plugin_api_version"));
  auto create = reinterpret_cast<CreateFn>(dlsym(h, "agrimap_plugin_create"));
  if (!version || !create) {
    failures_.push_back({path,
                         "not an agrimap plugin (no agrimap_plugin_api_version / "
                         "agrimap_plugin_create symbols)"});
    dlclose(h);
    return false;
  }
  if (version() != AGRIMAP_PLUGIN_API_VERSION) {
    failures_.push_back({path, "plugin API version " + std::to_string(version()) +
                                   ", this agrimap needs " +
                                   std::to_string(AGRIMAP_PLUGIN_API_VERSION)});
    dlclose(h);
    return false;
  }
  using AbiFn = unsigned long long (*)();
  auto abi = reinterpret_cast<AbiFn>(dlsym(h, "agrimap_plugin_abi"));
  if (!abi || abi() != abi_signature()) {
    failures_.push_back({path,
                         "plugin was built against another agrimap (its type layouts "
                         "differ): rebuild it"});
    dlclose(h);
    return false;
  }
  std::unique_ptr<Plugin> plugin;
  try {
    plugin.reset(create());
  } catch (const std::exception& e) {
    failures_.push_back({path, std::string("plugin factory threw: ") + e.what()});
    dlclose(h);
    return false;
  }
  if (!plugin) {
    failures_.push_back({path, "plugin factory returned null"});
    dlclose(h);
    return false;
  }
  for (const auto& p : plugin->pipelines()) {
    if (!p->declaration_errors.empty()) {
      failures_.push_back({path, "pipeline '" + p->id + "': " + p->declaration_errors.front()});
      plugin.reset();
      dlclose(h);
      return false;
    }
  }
  const std::string id = plugin->info().id;
  for (const auto& e : entries_) {
    if (e.info.id == id) {
      failures_.push_back({path, "plugin id '" + id + "' already loaded from " + e.path});
      plugin.reset();
      dlclose(h);
      return false;
    }
  }
  handles_.push_back(h);
  add(std::move(plugin), path);
  return true;
}

void PluginRegistry::add(std::unique_ptr<Plugin> plugin, std::string origin) {
  Entry e{plugin->info(), std::move(origin), {}};
  for (const auto& p : plugin->pipelines()) {
    auto copy = std::make_shared<PipelineDef>(*p);
    copy->plugin_id = e.info.id;
    e.pipelines.push_back(std::move(copy));
  }
  entries_.push_back(std::move(e));
  objects_.push_back(std::move(plugin));
}

std::shared_ptr<const PipelineDef> PluginRegistry::find_pipeline(const std::string& id) const {
  for (const auto& e : entries_) {
    for (const auto& p : e.pipelines) {
      if (p->id == id) return p;
    }
  }
  return nullptr;
}

std::vector<std::string> PluginRegistry::pipeline_ids() const {
  std::vector<std::string> ids;
  for (const auto& e : entries_) {
    for (const auto& p : e.pipelines) ids.push_back(p->id);
  }
  return ids;
}

std::string default_plugin_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || !exe.is_absolute()) return {};
  return (exe.parent_path().parent_path() / "lib" / "agrimap" / "plugins").string();
}

PluginPath plugin_path_dirs(const std::string& list) {
  PluginPath out;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    std::size_t end = list.find(':', begin);
    if (end == std::string::npos) end = list.size();
    const std::string entry = list.substr(begin, end - begin);
    if (fs::path(entry).is_absolute()) {
      out.dirs.push_back(entry);
    } else if (!list.empty()) {
      out.rejected.push_back(entry);
    }
    begin = end + 1;
  }
  return out;
}

}  // namespace agrimap::pipeline
