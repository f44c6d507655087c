#include <chrono>
#include <filesystem>
#include <iostream>

#include "cancel.h"
#include "commands.h"
#include "edit/apply_edits.h"
#include "edit/edit_json.h"
#include "io/atomic_file.h"
#include "io/dataset.h"
#include "io/export.h"
#include "pipeline/exportable.h"
#include "pipeline/hash.h"
#include "pipeline/param_json.h"
#include "pipeline/project.h"
#include "pipeline/registry.h"
#include "report.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;

// Progress on stderr, at most one line per 5 %.
void attach_progress(pipeline::Context& ctx, bool quiet) {
  auto last = std::make_shared<int>(-1);
  ctx.set_progress_callback([quiet, last](double f, const std::string& what) {
    const int pct = static_cast<int>(f * 100.0);
    if (quiet || pct / 5 == *last / 5) return;
    *last = pct;
    std::cerr << "agrimap-cli: " << pct << "% " << what << "\n";
  });
  ctx.set_log_callback([quiet](const pipeline::LogEntry& e) {
    if (e.level >= pipeline::LogLevel::kWarning ||
        (!quiet && e.level == pipeline::LogLevel::kInfo)) {
      std::cerr << "agrimap-cli: " << pipeline::level_name(e.level) << ": [" << e.source << "] "
                << e.message << "\n";
    }
  });
}

std::map<std::string, std::string> parse_streams(const std::vector<std::string>& items,
                                                 std::string& error) {
  std::map<std::string, std::string> out;
  for (const auto& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--stream '" + s + "': expected input=stream";
      return {};
    }
    out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return out;
}

// The run as a project file beside `path`: inputs relative to its folder (with their content
// hashes), streams, pipeline, every parameter value, the edits and the exports.
Status save_project(const std::string& path, const pipeline::PipelineDef& def,
                    const std::string& input, const std::map<std::string, std::string>& streams,
                    const pipeline::ParamValues& values, const std::vector<edit::Edit>& edits,
                    const std::vector<std::string>& exports) {
  pipeline::Project project;
  project.file = path;
  if (!input.empty()) {
    const auto hash = pipeline::hash_file(input);
    if (!hash.ok()) return Error{hash.error()};
    project.inputs.push_back(
        {pipeline::project_input_path(input, path), "xxh3:" + pipeline::to_hex(*hash)});
  }
  project.streams = streams;
  project.pipeline_id = def.id;
  project.pipeline_version = def.version;
  project.parameters = values;
  edit::set_project_edits(project, edits);
  project.exports = exports;
  return pipeline::save_project(project, path);
}

}  // namespace

int run_command(const RunOptions& opt) {
  pipeline::PluginRegistry registry;
  registry.load_directory(pipeline::default_plugin_dir());
  warn_plugin_failures(registry);
  auto lookup = [&](const std::string& id) { return registry.find_pipeline(id); };

  std::shared_ptr<const pipeline::PipelineDef> def;
  pipeline::ParamValues values;
  std::string input;
  std::vector<std::string> exports;
  std::vector<edit::Edit> edits;  // the project's, applied to the products before export
  std::string stream_error;
  auto streams = parse_streams(opt.streams, stream_error);
  if (!stream_error.empty()) return print_error(stream_error), 2;

  if (!opt.project.empty()) {
    if (!opt.pipeline.empty() || !opt.input.empty()) {
      return print_error("give either a project file or --pipeline with --input, not both"), 2;
    }
    auto project = pipeline::load_project(opt.project, lookup);
    if (!project.ok()) return print_error(project.error()), 2;
    if (project->inputs.empty()) return print_error(opt.project + ": the project has no inputs"), 2;
    for (const auto& problem : pipeline::check_inputs(*project)) {
      return print_error(opt.project + ": " + problem), 2;
    }
    def = registry.find_pipeline(project->pipeline_id);
    values = project->parameters;
    input = project->resolve(0);
    exports = project->exports;
    auto project_edits = edit::project_edits(*project);
    if (!project_edits.ok()) return print_error(project_edits.error()), 2;
    edits = std::move(*project_edits);
    for (const auto& [k, v] : project->streams) streams.emplace(k, v);
  } else {
    if (opt.pipeline.empty()) {
      return print_error("run needs a project file, or --pipeline ID and --input FILE"), 2;
    }
    def = registry.find_pipeline(opt.pipeline);
    if (!def) {
      std::string known;
      for (const auto& id : registry.pipeline_ids()) known += (known.empty() ? "" : ", ") + id;
      return print_error("unknown pipeline '" + opt.pipeline + "' (installed: " + known + ")"), 2;
    }
    input = opt.input;
    if (input.empty() && !def->inputs.empty()) {
      return print_error("pipeline '" + def->id + "' needs --input FILE"), 2;
    }
  }
  pipeline::ParamValues all = def->defaults();
  for (const auto& [k, v] : values) all[k] = v;
  for (const auto& issue : def->apply_overrides(opt.sets, all)) {
    return print_error("--set " + issue.key + ": " + issue.message), 2;
  }
  for (const auto& issue : def->validate(all)) {
    return print_error("parameter '" + issue.key + "': " + issue.message), 2;
  }
  if (exports.empty()) exports = def->exports;

  std::shared_ptr<pipeline::FrameSource> source;
  if (def->inputs.empty()) {
    // Generators (simulators) read no recording: one empty frame drives their batch steps.
    if (!input.empty()) return print_error("pipeline '" + def->id + "' takes no input file"), 2;
    source = std::make_shared<pipeline::MemoryFrameSource>(
        std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}});
  } else {
    auto dataset = io::open_dataset(input);
    if (!dataset.ok()) return print_error(dataset.error()), 2;
    auto made = io::make_frame_source(*dataset, *def, streams);
    if (!made.ok()) return print_error(made.error()), 2;
    source = *made;
  }

  // One pass, never revisited: per-frame results are not cached (only the latest is kept).
  pipeline::SessionOptions one_pass;
  one_pass.cache_frames = false;
  pipeline::Session session(def, source, one_pass);
  if (auto issues = session.set_params(all); !issues.empty()) {
    return print_error("parameter '" + issues[0].key + "': " + issues[0].message), 2;
  }
  attach_progress(session.context(), opt.quiet);
  cancel_on_signals(session.context());
  const auto t0 = std::chrono::steady_clock::now();
  const pipeline::RunOutcome outcome = session.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) return print_error(opt.out + ": cannot create output folder (" + ec.message() + ")"), 1;
  std::vector<ReportInput> inputs;
  const auto input_hash = pipeline::hash_file(input);  // one pass over the input, used twice
  const std::string input_xxh3 = input_hash.ok() ? "xxh3:" + pipeline::to_hex(*input_hash) : "";
  if (!input.empty()) inputs.push_back({input, input_xxh3});
  io::ExportProvenance provenance;
  provenance.pipeline = def->id + "@" + std::to_string(def->version);
  provenance.parameters_json = pipeline::values_to_json(session.params()).dump();
  for (const auto& in : inputs) provenance.input_hashes[in.path] = in.hash;
  std::vector<ReportProduct> written;
  int rc = 0;
  pipeline::ProductMap products = session.products();
  for (const auto& o : edit::apply_edits(products, edits)) {
    if (!o.applied) std::cerr << "agrimap-cli: warning: " << edit::outcome_message(o) << "\n";
  }
  if (outcome.state == pipeline::RunState::kDone) {
    for (const auto& name : exports) {
      auto it = products.find(name);
      if (it == products.end()) {
        print_error("pipeline '" + def->id + "' made no product '" + name + "'");
        rc = 1;
        continue;
      }
      if (const auto* e = it->second.get<pipeline::ExportablePtr>()) {
        auto files = (*e)->write(opt.out, session.context());
        if (!files.ok()) {
          print_error(files.error());
          rc = 1;
          continue;
        }
        for (const auto& f : *files) written.push_back({name, f, it->second.type_name()});
        continue;
      }
      auto paths = io::export_product_files(it->second, name, opt.out, provenance);
      if (!paths.ok()) {
        print_error(paths.error());
        rc = 1;
        continue;
      }
      for (const auto& p : *paths) {
        written.push_back({name, fs::path(p).filename().string(), it->second.type_name()});
      }
    }
  }
  const auto report = make_report(session, outcome, {{input, input_xxh3}}, written, wall);
  const std::string report_path = (fs::path(opt.out) / "report.json").string();
  if (auto s = io::write_file_atomically(report_path, report.dump(2) + "\n"); !s.ok()) {
    return print_error(s.error()), 1;
  }
  switch (outcome.state) {
    case pipeline::RunState::kDone:
      break;
    case pipeline::RunState::kCancelled:
      return print_error("cancelled"), 130;
    default:
      return print_error(outcome.error.empty() ? "run did not finish" : outcome.error), 1;
  }
  if (!opt.save_project.empty()) {
    auto s = save_project(opt.save_project, *def, input, streams, session.params(), edits, exports);
    if (!s.ok()) return print_error(s.error()), 1;
  }
  if (!opt.quiet) std::cerr << "agrimap-cli: wrote " << report_path << "\n";
  return rc;
}

}  // namespace agrimap::cli
