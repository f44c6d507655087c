// The project file: one JSON document naming the inputs (with content hashes), the stream
// choices, the pipeline and its parameter values, the edits and the export targets, so that
// `agrimap-cli run project.json` reproduces a workbench session. Unknown keys are errors.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "model/expected.h"
#include "pipeline/param.h"
#include "pipeline/pipeline.h"

namespace agrimap::pipeline {

constexpr int kProjectSchemaVersion = 1;

struct ProjectInput {
  std::string path;  // as written in the file: relative paths are relative to the project
  std::string hash;  // "xxh3:<16 hex>" of the content, or "" when not recorded
};

struct Project {
  std::string file;  // where it was loaded from / saved to
  std::vector<ProjectInput> inputs;
  std::map<std::string, std::string> streams;  // pipeline input -> dataset stream
  std::string pipeline_id;
  int pipeline_version = 0;          // 0: not recorded
  std::string preset;                // a preset of the pipeline (preset.h), "" for none
  ParamValues parameters;            // over the preset (or the defaults): only what differs
  std::vector<std::string> edits;    // serialised edit commands (core/edit)
  std::vector<std::string> exports;  // product names to write; empty: pipeline's
  // The file formats to write: "FORMAT" (every product that has it) or "PRODUCT.FORMAT";
  // empty (and absent from older projects): every format (run/run_export.h).
  std::vector<std::string> formats;

  // Absolute path of input `i`, resolved against the project file's folder.
  std::string resolve(std::size_t i) const;
};

// Parses and checks structure and types; parameter values are checked against `lookup`
// (which returns the pipeline for an id, or null) so that errors name the key.
Expected<Project> load_project(
    const std::string& path,
    const std::function<std::shared_ptr<const PipelineDef>(const std::string&)>& lookup);
Expected<Project> parse_project(
    const std::string& text, const std::string& path,
    const std::function<std::shared_ptr<const PipelineDef>(const std::string&)>& lookup);
std::string project_to_text(const Project& project);

// Writes `project` to `path` atomically (the folder must exist); errors name the file.
Status save_project(const Project& project, const std::string& path);
// How a project saved at `project_file` names the input at `input`: relative to the project's
// folder (so that the two can move together), or absolute when they share no folder.
std::string project_input_path(const std::string& input, const std::string& project_file);

// Inputs that are missing or whose content hash changed, one message each, by name.
std::vector<std::string> check_inputs(const Project& project);

}  // namespace agrimap::pipeline
