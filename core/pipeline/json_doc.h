// Reading agrimap's own JSON documents (project files, presets) with one error style: every
// message starts with "PATH: " and names the key at fault.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "model/expected.h"
#include "pipeline/param.h"
#include "pipeline/pipeline.h"

namespace agrimap::pipeline {

// Parses `text` as a JSON object of `kind` ("project", "preset") whose schema version sits
// under `schema_key` and must equal `version`; keys outside `keys` are errors. `where` is
// "PATH: ".
Expected<nlohmann::json> parse_document(const std::string& text, const std::string& where,
                                        const std::string& kind, const std::string& schema_key,
                                        int version, const std::set<std::string>& keys);
Status only_keys(const nlohmann::json& j, const std::set<std::string>& allowed,
                 const std::string& where);
// The values of a `parameters` object, each checked against its spec in `def`; unknown and
// unused keys are errors.
Expected<ParamValues> parameters_from_json(const nlohmann::json& j, const PipelineDef& def,
                                           const std::string& where);

}  // namespace agrimap::pipeline
