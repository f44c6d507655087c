// The contract between agrimap and a plugin shared library. A plugin exports two C symbols
// (AGRIMAP_DECLARE_PLUGIN does it): its API version and a factory for its Plugin object.
// The registry refuses a plugin whose API version differs from AGRIMAP_PLUGIN_API_VERSION.
#pragma once

#include <cstdint>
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

// A fingerprint of the layouts of the types that cross the plugin boundary. The registry
// refuses a plugin built against other layouts even when the API version matches (a plugin
// left over from an older build would otherwise crash the program).
constexpr std::uint64_t abi_signature() {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint64_t s :
       {sizeof(PipelineDef), sizeof(StepDef), sizeof(ParamSpec), sizeof(InputSpec), sizeof(Product),
        sizeof(PluginInfo), sizeof(ParamValue), sizeof(Context)}) {
    h = (h ^ s) * 1099511628211ull;
  }
  return h;
}

}  // namespace agrimap::pipeline

#define AGRIMAP_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define AGRIMAP_DECLARE_PLUGIN(PluginClass)                                                     \
  AGRIMAP_PLUGIN_EXPORT int agrimap_plugin_api_version() { return AGRIMAP_PLUGIN_API_VERSION; } \
  AGRIMAP_PLUGIN_EXPORT unsigned long long agrimap_plugin_abi() {                               \
    return agrimap::pipeline::abi_signature();                                                  \
  }                                                                                             \
  AGRIMAP_PLUGIN_EXPORT agrimap::pipeline::Plugin* agrimap_plugin_create() {                    \
    return new PluginClass();                                                                   \
  }
