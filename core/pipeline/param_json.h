// JSON forms of parameter values and specs, shared by project files, reports and
// `agrimap-cli plugins --json`.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "pipeline/param.h"
#include "pipeline/pipeline.h"
#include "pipeline/plugin_api.h"

namespace agrimap::pipeline {

nlohmann::json value_to_json(const ParamValue& value);
// Checks the JSON kind against the spec's type; the error names the key.
Expected<ParamValue> value_from_json(const ParamSpec& spec, const nlohmann::json& j);
nlohmann::json values_to_json(const ParamValues& values);
nlohmann::json spec_to_json(const ParamSpec& spec);
nlohmann::json pipeline_to_json(const PipelineDef& def);
nlohmann::json plugin_to_json(const PluginInfo& info,
                              const std::vector<std::shared_ptr<const PipelineDef>>& pipelines);

}  // namespace agrimap::pipeline
