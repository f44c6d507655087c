#include "pipeline/json_doc.h"

#include "pipeline/param_json.h"

namespace agrimap::pipeline {

using nlohmann::json;

Status only_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!allowed.count(it.key())) return Error{where + "unknown key '" + it.key() + "'"};
  }
  return {};
}

Expected<json> parse_document(const std::string& text, const std::string& where,
                              const std::string& kind, const std::string& schema_key, int version,
                              const std::set<std::string>& keys) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{where + "not valid JSON (" + std::string(e.what()) + ")"};
  }
  if (!j.is_object()) return Error{where + "a " + kind + " must be a JSON object"};
  if (auto s = only_keys(j, keys, where); !s.ok()) return Error{s.error()};
  if (!j.contains(schema_key) || !j[schema_key].is_number_integer()) {
    return Error{where + "missing schema version '" + schema_key + "'"};
  }
  if (j[schema_key].get<int>() != version) {
    return Error{where + "schema version " + j[schema_key].dump() + " is not supported (" +
                 std::to_string(version) + " is)"};
  }
  return j;
}

Expected<ParamValues> parameters_from_json(const json& j, const PipelineDef& def,
                                           const std::string& where) {
  if (!j.is_object()) return Error{where + "'parameters' must be an object"};
  ParamValues out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const ParamSpec* spec = def.find_param(it.key());
    if (!spec) {
      return Error{where + "parameter '" + it.key() + "' is unknown or unused in pipeline '" +
                   def.id + "'"};
    }
    auto v = value_from_json(*spec, *it);
    if (!v.ok()) return Error{where + v.error()};
    out[it.key()] = *v;
  }
  return out;
}

}  // namespace agrimap::pipeline
