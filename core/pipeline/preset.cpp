#include "pipeline/preset.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/json_doc.h"
#include "pipeline/param_json.h"

namespace agrimap::pipeline {

using nlohmann::json;

namespace {

bool valid_name(const std::string& name) {
  if (name.empty() || name.front() == '-' || name.back() == '-') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

Expected<std::string> string_field(const json& j, const char* key, const std::string& where,
                                   bool required) {
  if (!j.contains(key)) {
    if (required) return Error{where + "missing '" + key + "'"};
    return std::string();
  }
  if (!j[key].is_string()) return Error{where + "'" + key + "' must be a string"};
  return j[key].get<std::string>();
}

}  // namespace

Expected<Preset> parse_preset(const std::string& text, const std::string& path,
                              const PipelineLookup& lookup) {
  const std::string where = path + ": ";
  auto doc = parse_document(text, where, "preset", "agrimap_preset", kPresetSchemaVersion,
                            {"agrimap_preset", "name", "pipeline", "description", "parameters"});
  if (!doc.ok()) return Error{doc.error()};
  const json& j = *doc;
  Preset p;
  p.file = path;
  auto name = string_field(j, "name", where, true);
  if (!name.ok()) return Error{name.error()};
  if (!valid_name(*name)) {
    return Error{where + "name '" + *name +
                 "' must be lower-case letters, digits, '.' and '-' (e.g. carmen-keyframes)"};
  }
  p.name = *name;
  auto id = string_field(j, "pipeline", where, true);
  if (!id.ok()) return Error{id.error()};
  p.pipeline_id = *id;
  auto description = string_field(j, "description", where, false);
  if (!description.ok()) return Error{description.error()};
  p.description = *description;
  auto def = lookup ? lookup(p.pipeline_id) : nullptr;
  if (!def) return Error{where + "pipeline '" + p.pipeline_id + "' is not installed"};
  if (!j.contains("parameters")) return Error{where + "'parameters' must be an object"};
  auto values = parameters_from_json(j["parameters"], *def, where);
  if (!values.ok()) return Error{values.error()};
  p.values = std::move(*values);
  for (const auto& issue : def->validate(with_preset(def->defaults(), p))) {
    return Error{where + "parameter '" + issue.key + "': " + issue.message};
  }
  return p;
}

Expected<Preset> load_preset(const std::string& path, const PipelineLookup& lookup) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open preset file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_preset(ss.str(), path, lookup);
}

std::string preset_to_text(const Preset& p) {
  json j = {{"agrimap_preset", kPresetSchemaVersion},
            {"name", p.name},
            {"pipeline", p.pipeline_id},
            {"description", p.description},
            {"parameters", values_to_json(p.values)}};
  return j.dump(2) + "\n";
}

ParamValues with_preset(const ParamValues& values, const Preset& preset) {
  ParamValues out = values;
  for (const auto& [k, v] : preset.values) out[k] = v;
  return out;
}

ParamValues differing_values(const PipelineDef& def, const Preset* preset,
                             const ParamValues& values) {
  const ParamValues base = preset ? with_preset(def.defaults(), *preset) : def.defaults();
  ParamValues out;
  for (const auto& [k, v] : values) {
    auto it = base.find(k);
    if (it == base.end() || !(it->second == v)) out[k] = v;
  }
  return out;
}

std::string user_preset_dir() {
  namespace fs = std::filesystem;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
    return (fs::path(xdg) / "agrimap" / "presets").string();
  }
  const char* home = std::getenv("HOME");
  if (!home || !*home) return {};  // never the working directory
  return (fs::path(home) / ".config" / "agrimap" / "presets").string();
}

}  // namespace agrimap::pipeline
