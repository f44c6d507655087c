#include "pipeline/project.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "model/atomic_file.h"
#include "pipeline/hash.h"
#include "pipeline/json_doc.h"
#include "pipeline/param_json.h"

namespace agrimap::pipeline {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

Expected<std::vector<std::string>> string_list(const json& j, const std::string& where) {
  if (!j.is_array()) return Error{where + " must be a list of strings"};
  std::vector<std::string> out;
  for (const auto& e : j) {
    if (!e.is_string()) return Error{where + " must be a list of strings"};
    out.push_back(e.get<std::string>());
  }
  return out;
}

}  // namespace

std::string Project::resolve(std::size_t i) const {
  const fs::path p(inputs.at(i).path);
  if (p.is_absolute() || file.empty()) return p.string();
  return (fs::absolute(file).parent_path() / p).lexically_normal().string();
}

Expected<Project> load_project(
    const std::string& path,
    const std::function<std::shared_ptr<const PipelineDef>(const std::string&)>& lookup) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open project file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_project(ss.str(), path, lookup);
}

Expected<Project> parse_project(
    const std::string& text, const std::string& path,
    const std::function<std::shared_ptr<const PipelineDef>(const std::string&)>& lookup) {
  const std::string where = path + ": ";
  auto doc = parse_document(text, where, "project", "agrimap_project", kProjectSchemaVersion,
                            {"agrimap_project", "inputs", "streams", "pipeline", "preset",
                             "parameters", "edits", "exports", "formats"});
  if (!doc.ok()) return Error{doc.error()};
  const json& j = *doc;
  Project p;
  p.file = path;
  if (j.contains("inputs")) {
    if (!j["inputs"].is_array()) return Error{where + "'inputs' must be a list"};
    for (const auto& e : j["inputs"]) {
      if (!e.is_object() || !e.contains("path") || !e["path"].is_string()) {
        return Error{where + "each input needs a string 'path'"};
      }
      if (auto s = only_keys(e, {"path", "hash"}, where + "inputs: "); !s.ok()) {
        return Error{s.error()};
      }
      p.inputs.push_back({e["path"].get<std::string>(), e.value("hash", std::string())});
    }
  }
  if (j.contains("streams")) {
    if (!j["streams"].is_object()) return Error{where + "'streams' must be an object"};
    for (auto it = j["streams"].begin(); it != j["streams"].end(); ++it) {
      if (!it->is_string()) return Error{where + "streams: '" + it.key() + "' must be a string"};
      p.streams[it.key()] = it->get<std::string>();
    }
  }
  if (!j.contains("pipeline") || !j["pipeline"].is_object() || !j["pipeline"].contains("id") ||
      !j["pipeline"]["id"].is_string()) {
    return Error{where + "missing 'pipeline': {\"id\": ...}"};
  }
  if (auto s = only_keys(j["pipeline"], {"id", "version"}, where + "pipeline: "); !s.ok()) {
    return Error{s.error()};
  }
  p.pipeline_id = j["pipeline"]["id"].get<std::string>();
  p.pipeline_version = j["pipeline"].value("version", 0);
  auto def = lookup ? lookup(p.pipeline_id) : nullptr;
  if (!def) return Error{where + "pipeline '" + p.pipeline_id + "' is not installed"};
  if (p.pipeline_version && p.pipeline_version != def->version) {
    return Error{where + "pipeline '" + p.pipeline_id + "' is version " +
                 std::to_string(def->version) + ", the project was made with version " +
                 std::to_string(p.pipeline_version)};
  }
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) return Error{where + "'preset' must be a string"};
    p.preset = j["preset"].get<std::string>();
  }
  if (j.contains("parameters")) {
    auto values = parameters_from_json(j["parameters"], *def, where);
    if (!values.ok()) return Error{values.error()};
    p.parameters = std::move(*values);
  }
  // With a preset, cross-field rules are judged once the preset is applied (run_spec.h);
  // each value's own type and range are checked here either way.
  ParamValues all = def->defaults();
  for (const auto& [k, v] : p.parameters) all[k] = v;
  for (const auto& issue : def->validate(all)) {
    const ParamSpec* spec = def->find_param(issue.key);
    const bool own = spec && p.parameters.count(issue.key) &&
                     !check_value(*spec, p.parameters.at(issue.key)).empty();
    if (!p.preset.empty() && !own) continue;
    return Error{where + "parameter '" + issue.key + "': " + issue.message};
  }
  if (j.contains("edits")) {
    if (!j["edits"].is_array()) return Error{where + "'edits' must be a list"};
    // Each edit's own fields are checked by core/edit (edit::project_edits), which knows them.
    for (std::size_t i = 0; i < j["edits"].size(); ++i) {
      const json& e = j["edits"][i];
      if (!e.is_object() || !e.contains("kind") || !e["kind"].is_string()) {
        return Error{where + "edits[" + std::to_string(i) + "] must be an object with a 'kind'"};
      }
      p.edits.push_back(e.dump());
    }
  }
  if (j.contains("exports")) {
    auto e = string_list(j["exports"], where + "'exports'");
    if (!e.ok()) return Error{e.error()};
    p.exports = *e;
  }
  if (j.contains("formats")) {  // checked against the products by run::check_exports
    auto f = string_list(j["formats"], where + "'formats'");
    if (!f.ok()) return Error{f.error()};
    p.formats = *f;
  }
  return p;
}

std::string project_to_text(const Project& p) {
  json inputs = json::array();
  for (const auto& in : p.inputs) {
    json e = {{"path", in.path}};
    if (!in.hash.empty()) e["hash"] = in.hash;
    inputs.push_back(e);
  }
  json edits = json::array();
  for (const auto& e : p.edits) edits.push_back(json::parse(e));
  json j = {{"agrimap_project", kProjectSchemaVersion},
            {"inputs", inputs},
            {"streams", p.streams},
            {"pipeline", {{"id", p.pipeline_id}, {"version", p.pipeline_version}}},
            {"parameters", values_to_json(p.parameters)},
            {"edits", edits},
            {"exports", p.exports}};
  if (!p.preset.empty()) j["preset"] = p.preset;
  if (!p.formats.empty()) j["formats"] = p.formats;  // absent: every format, as before
  return j.dump(2) + "\n";
}

Status save_project(const Project& project, const std::string& path) {
  return write_file_atomically(path, project_to_text(project));
}

std::string project_input_path(const std::string& input, const std::string& project_file) {
  const fs::path in = fs::absolute(input).lexically_normal();
  const fs::path dir = fs::absolute(project_file).parent_path().lexically_normal();
  const fs::path rel = in.lexically_relative(dir);
  // Only the root in common ("../../../data"): the absolute path says more.
  if (rel.empty() || std::distance(dir.begin(), dir.end()) <= 1) return in.string();
  const fs::path first = *rel.begin();
  if (first == ".." && std::distance(in.begin(), in.end()) > 1 &&
      *std::next(in.begin()) != *std::next(dir.begin())) {
    return in.string();
  }
  return rel.string();
}

std::vector<std::string> check_inputs(const Project& p) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < p.inputs.size(); ++i) {
    const std::string abs = p.resolve(i);
    std::error_code ec;
    if (!fs::exists(abs, ec)) {
      problems.push_back("input '" + p.inputs[i].path + "' is missing (looked for " + abs + ")");
      continue;
    }
    if (p.inputs[i].hash.empty()) continue;
    auto h = hash_file(abs);
    if (!h.ok()) {
      problems.push_back(h.error());
    } else if (hash_text(*h) != p.inputs[i].hash) {
      problems.push_back("input '" + p.inputs[i].path +
                         "' has changed since the project was saved (hash " + p.inputs[i].hash +
                         ", now " + hash_text(*h) + ")");
    }
  }
  return problems;
}

}  // namespace agrimap::pipeline
