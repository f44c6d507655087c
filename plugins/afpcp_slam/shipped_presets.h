// The values of a preset shipped beside the plugins (`presets/*.json`), for the tests and the
// benchmark: they run exactly what the docs tell a user to run (`--preset NAME`), with the
// few per-log settings (`overrides`) the docs name beside it.
#pragma once

#include <string>

#include "pipeline/preset.h"
#include "pipelines.h"

namespace agrimap::afpcp {

// `dir` holds the shipped presets (the build's lib/agrimap/plugins/presets).
inline Expected<pipeline::ParamValues> shipped_scan_preset(
    const std::string& dir, const std::string& name, const pipeline::ParamValues& overrides = {}) {
  const auto scan = make_scan_pipeline();
  auto preset = pipeline::load_preset(dir + "/" + name + ".json", [&](const std::string& id) {
    return id == scan->id ? scan : nullptr;
  });
  if (!preset.ok()) return Error{preset.error()};
  pipeline::ParamValues values = preset->values;
  for (const auto& [k, v] : overrides) values[k] = v;
  return values;
}

}  // namespace agrimap::afpcp
