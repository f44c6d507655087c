// Named parameter sets for a pipeline: shipped beside the plugins (`<plugin dir>/presets/`)
// and the user's own (`$XDG_CONFIG_HOME/agrimap/presets/`, else `~/.config/agrimap/presets/`),
// one JSON file each, checked like project files:
//   {"agrimap_preset": 1, "name": "carmen-keyframes", "pipeline": "cartographer2d_scan",
//    "description": "...", "parameters": {"use_odometry": false, ...}}
// A run applies its preset's values over the defaults and its own values over the preset.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/param.h"
#include "pipeline/pipeline.h"

namespace agrimap::pipeline {

constexpr int kPresetSchemaVersion = 1;

struct Preset {
  std::string name;         // lower-case words and digits joined by '-', unique per pipeline
  std::string pipeline_id;  // the pipeline it is for
  std::string description;  // one or two sentences: which recordings it suits
  ParamValues values;       // the values it sets; the others keep their defaults
  std::string file;         // where it was read from
  bool user = false;        // from the user's folder, not shipped
};

using PipelineLookup = std::function<std::shared_ptr<const PipelineDef>(const std::string&)>;

// Parses and checks a preset; errors name the file and the key (unknown keys, unknown or
// unused parameters, out-of-range values, values that fail the pipeline's cross checks).
Expected<Preset> parse_preset(const std::string& text, const std::string& path,
                              const PipelineLookup& lookup);
Expected<Preset> load_preset(const std::string& path, const PipelineLookup& lookup);
std::string preset_to_text(const Preset& preset);

// `values` with the preset's values applied (all other keys kept).
ParamValues with_preset(const ParamValues& values, const Preset& preset);
// The entries of `values` that differ from the pipeline's defaults with `preset` applied (or
// from the plain defaults when `preset` is null): what a project records beside the name.
ParamValues differing_values(const PipelineDef& def, const Preset* preset,
                             const ParamValues& values);

// The user's preset folder (it need not exist); empty when there is no home folder.
std::string user_preset_dir();

}  // namespace agrimap::pipeline
