#include "pipeline/param_json.h"

#include <nlohmann/json.hpp>

namespace agrimap::pipeline {

using nlohmann::json;

namespace {

json roi_to_json(const Roi& r) {
  return {{"min_x", r.min_x},         {"min_y", r.min_y},         {"min_z", r.min_z},
          {"max_x", r.max_x},         {"max_y", r.max_y},         {"max_z", r.max_z},
          {"range_min", r.range_min}, {"range_max", r.range_max}, {"frame", r.frame}};
}

Expected<Roi> roi_from_json(const std::string& key, const json& j) {
  if (!j.is_object()) return Error{"parameter '" + key + "': expected an ROI object"};
  Roi r;
  for (auto it = j.begin(); it != j.end(); ++it) {
    double* field = nullptr;
    const std::string& k = it.key();
    if (k == "frame") {
      if (!it->is_string()) return Error{"parameter '" + key + "': frame must be a string"};
      r.frame = it->get<std::string>();
      continue;
    }
    if (k == "min_x") field = &r.min_x;
    if (k == "min_y") field = &r.min_y;
    if (k == "min_z") field = &r.min_z;
    if (k == "max_x") field = &r.max_x;
    if (k == "max_y") field = &r.max_y;
    if (k == "max_z") field = &r.max_z;
    if (k == "range_min") field = &r.range_min;
    if (k == "range_max") field = &r.range_max;
    if (!field) return Error{"parameter '" + key + "': unknown ROI field '" + k + "'"};
    if (!it->is_number()) return Error{"parameter '" + key + "': " + k + " must be a number"};
    *field = it->get<double>();
  }
  return r;
}

}  // namespace

json value_to_json(const ParamValue& value) {
  struct Visitor {
    json operator()(bool b) const { return b; }
    json operator()(std::int64_t i) const { return i; }
    json operator()(double d) const { return d; }
    json operator()(const std::string& s) const { return s; }
    json operator()(const Roi& r) const { return roi_to_json(r); }
  };
  return std::visit(Visitor{}, value);
}

Expected<ParamValue> value_from_json(const ParamSpec& spec, const json& j) {
  const std::string where = "parameter '" + spec.key + "': ";
  switch (spec.type) {
    case ParamType::kBool:
      if (!j.is_boolean()) return Error{where + "expected true or false"};
      return ParamValue{j.get<bool>()};
    case ParamType::kInt:
      if (!j.is_number_integer()) return Error{where + "expected an integer"};
      return ParamValue{j.get<std::int64_t>()};
    case ParamType::kDouble:
      if (!j.is_number()) return Error{where + "expected a number"};
      return ParamValue{j.get<double>()};
    case ParamType::kRoi: {
      auto r = roi_from_json(spec.key, j);
      if (!r.ok()) return Error{r.error()};
      return ParamValue{*r};
    }
    default:
      if (!j.is_string()) return Error{where + "expected a string"};
      return ParamValue{j.get<std::string>()};
  }
}

json values_to_json(const ParamValues& values) {
  json j = json::object();
  for (const auto& [k, v] : values) j[k] = value_to_json(v);
  return j;
}

json spec_to_json(const ParamSpec& s) {
  json j = {{"key", s.key},
            {"label", s.label},
            {"type", type_name(s.type)},
            {"default", value_to_json(s.default_value)},
            {"unit", s.unit},
            {"help", s.help},
            {"affects", s.affects}};
  j["min"] = s.min ? json(*s.min) : json(nullptr);
  j["max"] = s.max ? json(*s.max) : json(nullptr);
  if (s.type == ParamType::kEnum) j["choices"] = s.choices;
  if (s.type == ParamType::kFile) j["file_filter"] = s.file_filter;
  return j;
}

json pipeline_to_json(const PipelineDef& def) {
  json steps = json::array();
  for (const auto& s : def.steps) {
    steps.push_back({{"id", s.id},
                     {"label", s.label},
                     {"version", s.version},
                     {"kind", s.kind == StepKind::kPerFrame ? "per_frame" : "batch"},
                     {"inputs", s.inputs},
                     {"outputs", s.outputs},
                     {"stateful", s.stateful}});
  }
  json inputs = json::array();
  for (const auto& in : def.inputs) {
    inputs.push_back(
        {{"name", in.name}, {"type", in.type}, {"optional", in.optional}, {"help", in.help}});
  }
  json params = json::array();
  for (const auto& p : def.params) params.push_back(spec_to_json(p));
  return {{"id", def.id},           {"label", def.label},    {"description", def.description},
          {"version", def.version}, {"inputs", inputs},      {"steps", steps},
          {"parameters", params},   {"exports", def.exports}};
}

json plugin_to_json(const PluginInfo& info,
                    const std::vector<std::shared_ptr<const PipelineDef>>& pipelines) {
  json list = json::array();
  for (const auto& p : pipelines) list.push_back(pipeline_to_json(*p));
  return {{"id", info.id},
          {"version", info.version},
          {"display_name", info.display_name},
          {"paper_reference", info.paper_reference},
          {"description", info.description},
          {"pipelines", list}};
}

}  // namespace agrimap::pipeline
