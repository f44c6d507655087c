// One run, as the CLI and the workbench both describe it: the pipeline, its inputs (with
// content hashes), the stream each pipeline input reads, the parameter values, the map edits
// (typed, parsed once) and the products to export. Opened from a project file or filled from
// command-line flags; saved back as a project file. Both front ends go through these
// functions, so a project runs the same way in either.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "edit/grid_edit.h"
#include "model/expected.h"
#include "pipeline/pipeline.h"
#include "pipeline/preset.h"
#include "pipeline/project.h"

namespace agrimap::run {

using PipelineLookup =
    std::function<std::shared_ptr<const pipeline::PipelineDef>(const std::string&)>;
// The preset `name` of pipeline `pipeline_id`, or null (PluginRegistry::find_preset).
using PresetLookup =
    std::function<const pipeline::Preset*(const std::string& pipeline_id, const std::string& name)>;

struct RunSpec {
  std::shared_ptr<const pipeline::PipelineDef> pipeline;
  // Absolute (or as given on the command line) paths; hash "" when not recorded.
  std::vector<pipeline::ProjectInput> inputs;
  std::map<std::string, std::string> streams;  // pipeline input -> dataset stream
  std::optional<pipeline::Preset> preset;      // applied over the defaults
  pipeline::ParamValues values;                // over the preset (a project's saved values)
  std::vector<std::string> sets;               // `key=value` overrides over `values` (--set)
  std::vector<edit::Edit> edits;               // applied to the products before export
  std::vector<std::string> exports;            // product names; empty: the pipeline's
  std::vector<std::string> formats;            // FORMAT / PRODUCT.FORMAT; empty: every format

  // The first input's path, "" for a pipeline without inputs.
  std::string input() const { return inputs.empty() ? std::string() : inputs[0].path; }
  // `exports`, or the pipeline's own when empty.
  std::vector<std::string> export_names() const;
};

// Loads `path` (pipeline::load_project), requires an input, checks every input's presence and
// hash (check_inputs) and parses the edits. Errors read "PATH: ..." and name the key or the
// edit ("PATH: edits[2]: 'radius' must be ...").
// A project that names a preset needs it from `presets` ("PATH: preset 'x' of pipeline 'y' is
// not installed" otherwise).
Expected<RunSpec> open_project(const std::string& path, const PipelineLookup& lookup,
                               const PresetLookup& presets = {});

// Chooses the preset `name` for `spec` (replacing the project's); the error lists the
// pipeline's presets.
Status choose_preset(RunSpec& spec, const std::string& name,
                     const std::vector<const pipeline::Preset*>& available);

// Every name in export_names() is a product of the pipeline (an input or a step's output),
// and every item of `formats` a known format (check_formats); the error names the first that
// is not, with the closest name. Checked before a run, so a typo does not cost the whole run.
Status check_exports(const RunSpec& spec);

// The complete parameter values of `spec`: the pipeline's defaults, then the preset's, then
// `values`, then `sets`, validated together. The one place a value's layers are resolved. Errors
// name the key: "--set KEY: ..." for a bad override, "parameter 'KEY': ..." for a bad value.
Expected<pipeline::ParamValues> resolve_params(const RunSpec& spec);

// `spec` as a project saved at `project_file` (inputs relative to its folder when it is not
// empty, else as they are); the edits serialised; with a preset, its name and only the
// values that differ from it. Hashes are copied, not computed.
pipeline::Project to_project(const RunSpec& spec, const std::string& project_file);
// Hashes every input, then writes to_project() to `path` atomically; errors name the file.
Status save_project(const RunSpec& spec, const std::string& path);

}  // namespace agrimap::run
