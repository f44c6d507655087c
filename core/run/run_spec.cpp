#include "run/run_spec.h"

#include <algorithm>

#include "edit/edit_json.h"
#include "pipeline/hash.h"
#include "pipeline/suggest.h"
#include "run/run_export.h"

namespace agrimap::run {

std::vector<std::string> RunSpec::export_names() const {
  if (!exports.empty() || !pipeline) return exports;
  return pipeline->exports;
}

Expected<RunSpec> open_project(const std::string& path, const PipelineLookup& lookup,
                               const PresetLookup& presets) {
  auto project = pipeline::load_project(path, lookup);
  if (!project.ok()) return Error{project.error()};
  if (project->inputs.empty()) return Error{path + ": the project has no inputs"};
  for (const auto& problem : pipeline::check_inputs(*project)) {
    return Error{path + ": " + problem};
  }
  auto edits = edit::project_edits(*project);
  if (!edits.ok()) return Error{edits.error()};
  RunSpec spec;
  spec.pipeline = lookup(project->pipeline_id);  // load_project checked it is installed
  for (std::size_t i = 0; i < project->inputs.size(); ++i) {
    spec.inputs.push_back({project->resolve(i), project->inputs[i].hash});
  }
  if (!project->preset.empty()) {
    const pipeline::Preset* preset =
        presets ? presets(project->pipeline_id, project->preset) : nullptr;
    if (!preset) {
      return Error{path + ": preset '" + project->preset + "' of pipeline '" +
                   project->pipeline_id + "' is not installed"};
    }
    spec.preset = *preset;
  }
  spec.streams = project->streams;
  spec.values = project->parameters;
  spec.edits = std::move(*edits);
  spec.exports = project->exports;
  spec.formats = project->formats;
  return spec;
}

Status choose_preset(RunSpec& spec, const std::string& name,
                     const std::vector<const pipeline::Preset*>& available) {
  for (const pipeline::Preset* p : available) {
    if (p->name == name) {
      spec.preset = *p;
      return {};
    }
  }
  std::string known;
  std::vector<std::string> names;
  for (const pipeline::Preset* p : available) {
    known += (known.empty() ? "" : ", ") + p->name;
    names.push_back(p->name);
  }
  return Error{"--preset: pipeline '" + (spec.pipeline ? spec.pipeline->id : std::string()) +
               "' has no preset '" + name + "'" + pipeline::did_you_mean(name, names) + " (" +
               (known.empty() ? std::string("it has none") : "installed: " + known) + ")"};
}

Status check_exports(const RunSpec& spec) {
  if (!spec.pipeline) return Error{"no pipeline"};
  std::vector<std::string> products;
  for (const auto& in : spec.pipeline->inputs) products.push_back(in.name);
  for (const auto& step : spec.pipeline->steps) {
    products.insert(products.end(), step.outputs.begin(), step.outputs.end());
  }
  for (const auto& name : spec.export_names()) {
    if (std::find(products.begin(), products.end(), name) != products.end()) continue;
    std::string known;
    for (const auto& p : spec.pipeline->exports) known += (known.empty() ? "" : ", ") + p;
    return Error{"export '" + name + "': pipeline '" + spec.pipeline->id +
                 "' makes no such product" + pipeline::did_you_mean(name, products) +
                 " (its exports: " + known + ")"};
  }
  return check_formats(spec.formats, spec.export_names());
}

Expected<pipeline::ParamValues> resolve_params(const RunSpec& spec) {
  if (!spec.pipeline) return Error{"no pipeline"};
  const pipeline::PipelineDef& def = *spec.pipeline;
  pipeline::ParamValues all = def.defaults();
  if (spec.preset) all = pipeline::with_preset(all, *spec.preset);
  for (const auto& [key, value] : spec.values) all[key] = value;
  for (const auto& issue : def.apply_overrides(spec.sets, all)) {
    return Error{"--set " + issue.key + ": " + issue.message};
  }
  for (const auto& issue : def.validate(all)) {
    return Error{"parameter '" + issue.key + "': " + issue.message};
  }
  return all;
}

pipeline::Project to_project(const RunSpec& spec, const std::string& project_file) {
  pipeline::Project p;
  p.file = project_file;
  for (const auto& in : spec.inputs) {
    p.inputs.push_back(
        {project_file.empty() ? in.path : pipeline::project_input_path(in.path, project_file),
         in.hash});
  }
  p.streams = spec.streams;
  if (spec.pipeline) {
    p.pipeline_id = spec.pipeline->id;
    p.pipeline_version = spec.pipeline->version;
  }
  if (spec.preset) {
    p.preset = spec.preset->name;
    p.parameters = spec.pipeline
                       ? pipeline::differing_values(*spec.pipeline, &*spec.preset, spec.values)
                       : spec.values;
  } else {
    p.parameters = spec.values;
  }
  edit::set_project_edits(p, spec.edits);
  p.exports = spec.exports;
  p.formats = spec.formats;
  return p;
}

Status save_project(const RunSpec& spec, const std::string& path) {
  RunSpec hashed = spec;
  for (auto& in : hashed.inputs) {
    auto hash = pipeline::file_hash_text(in.path);
    if (!hash.ok()) return Error{hash.error()};
    in.hash = *hash;
  }
  return pipeline::save_project(to_project(hashed, path), path);
}

}  // namespace agrimap::run
