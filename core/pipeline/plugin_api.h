// The contract between agrimap and a plugin shared library. A plugin exports two C symbols
// (AGRIMAP_DECLARE_PLUGIN does it): its API version and a factory for its Plugin object.
// The registry refuses a plugin whose API version differs from AGRIMAP_PLUGIN_API_VERSION.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/pipeline.h"

#define AGRIMAP_PLUGIN_API_VERSION 1

namespace agrimap::pipeline {

struct PluginInfo {
  std::string id;       // snake_case, unique
  std::string version;  // semantic version of the plugin
  std::string display_name;
  std::string paper_reference;  // citation of the method's paper, or "" for utilities
  std::string description;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual PluginInfo info() const = 0;
  // A plugin may offer several pipelines, e.g. a method and its baseline.
  virtual std::vector<std::shared_ptr<const PipelineDef>> pipelines() const = 0;
};

}  // namespace agrimap::pipeline

#define AGRIMAP_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define AGRIMAP_DECLARE_PLUGIN(PluginClass)                                                     \
  AGRIMAP_PLUGIN_EXPORT int agrimap_plugin_api_version() { return AGRIMAP_PLUGIN_API_VERSION; } \
  AGRIMAP_PLUGIN_EXPORT agrimap::pipeline::Plugin* agrimap_plugin_create() {                    \
    return new PluginClass();                                                                   \
  }
