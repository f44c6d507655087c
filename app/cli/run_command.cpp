// `agrimap-cli run`: a project file or --pipeline with --input, run headless through core/run
// (the workbench's path too), then the products exported into --out with report.json.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cancel.h"
#include "commands.h"
#include "edit/apply_edits.h"
#include "edit/constraint_edit.h"
#include "io/atomic_file.h"
#include "pipeline/hash.h"
#include "pipeline/registry.h"
#include "pipeline/suggest.h"
#include "report.h"
#include "run/bind_source.h"
#include "run/run_export.h"
#include "run/run_spec.h"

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

Expected<std::map<std::string, std::string>> parse_streams(const std::vector<std::string>& items) {
  std::map<std::string, std::string> out;
  for (const auto& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      return Error{"--stream '" + s + "': expected input=stream"};
    out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return out;
}

// The run the flags describe: a project file, or --pipeline with --input; --stream choices
// win over the project's, --set overrides go on top of its values.
Expected<run::RunSpec> spec_from_flags(const RunOptions& opt,
                                       const pipeline::PluginRegistry& registry) {
  auto streams = parse_streams(opt.streams);
  if (!streams.ok()) return Error{streams.error()};
  run::RunSpec spec;
  if (!opt.project.empty()) {
    if (!opt.pipeline.empty()) {
      return Error{"give either a project file or --pipeline with --input, not both"};
    }
    auto opened = open_project_file(opt.project, registry);
    if (!opened.ok()) return Error{opened.error()};
    spec = std::move(*opened);
    if (!opt.input.empty()) {  // another recording of the project (a sweep's cell): no hash
      const std::string own = spec.input();
      std::error_code ec;
      if (!spec.edits.empty() && !fs::equivalent(own, opt.input, ec)) {
        // Edits name the stamps and cells of the recording they were made on.
        std::cerr << "agrimap-cli: warning: the project's " << spec.edits.size()
                  << " edits were made on " << own << ": not applied to " << opt.input << "\n";
        spec.edits.clear();
      }
      if (spec.inputs.empty()) spec.inputs.push_back({});
      spec.inputs[0] = {opt.input, ""};
    }
  } else {
    if (opt.pipeline.empty()) {
      return Error{"run needs a project file, or --pipeline ID and --input FILE"};
    }
    spec.pipeline = registry.find_pipeline(opt.pipeline);
    if (!spec.pipeline) {
      std::string known;
      for (const auto& id : registry.pipeline_ids()) known += (known.empty() ? "" : ", ") + id;
      return Error{"unknown pipeline '" + opt.pipeline + "'" +
                   pipeline::did_you_mean(opt.pipeline, registry.pipeline_ids()) +
                   " (installed: " + known + ")"};
    }
    if (!opt.input.empty()) spec.inputs.push_back({opt.input, ""});
    if (opt.input.empty() && !spec.pipeline->inputs.empty()) {
      return Error{"pipeline '" + spec.pipeline->id + "' needs --input FILE"};
    }
  }
  for (const auto& [k, v] : spec.streams) streams->emplace(k, v);
  spec.streams = std::move(*streams);
  if (!opt.preset.empty()) {
    auto chosen = run::choose_preset(spec, opt.preset, registry.presets(spec.pipeline->id));
    if (!chosen.ok()) return Error{chosen.error()};
  }
  spec.sets = opt.sets;
  if (!opt.formats.empty()) spec.formats = opt.formats;
  return spec;
}

// --out is a folder we can write into, made if missing: found before the run, not after it.
Status check_out_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    return Error{"--out " + out + ": is a file, not a folder"};
  }
  fs::create_directories(out, ec);
  if (ec) return Error{"--out " + out + ": cannot create the folder (" + ec.message() + ")"};
  const std::string probe = (fs::path(out) / ".agrimap-write-test").string();
  if (auto s = io::write_file_atomically(probe, ""); !s.ok()) {
    return Error{"--out " + out + ": cannot write into the folder (" + s.error() + ")"};
  }
  fs::remove(probe, ec);
  return {};
}

}  // namespace

Expected<run::RunSpec> open_project_file(const std::string& path,
                                         const pipeline::PluginRegistry& registry) {
  return run::open_project(
      path, [&](const std::string& id) { return registry.find_pipeline(id); },
      [&](const std::string& id, const std::string& name) {
        return registry.find_preset(id, name);
      });
}

int run_command(const RunOptions& opt) {
  pipeline::PluginRegistry registry;
  registry.load_installed();
  warn_plugin_failures(registry);
  auto spec = spec_from_flags(opt, registry);
  if (!spec.ok()) return print_error(spec.error()), 2;
  const auto def = spec->pipeline;
  const std::string input = spec->input();
  auto values = run::resolve_params(*spec);
  if (!values.ok()) return print_error(values.error()), 2;
  if (auto s = run::check_exports(*spec); !s.ok()) return print_error(s.error()), 2;
  if (auto s = check_out_folder(opt.out); !s.ok()) return print_error(s.error()), 2;

  std::shared_ptr<io::Dataset> dataset;
  if (def->inputs.empty() && !input.empty()) {
    return print_error("pipeline '" + def->id + "' takes no input file"), 2;
  }
  if (!def->inputs.empty()) {
    auto opened = io::open_dataset(input);
    if (!opened.ok()) return print_error(opened.error()), 2;
    dataset = *opened;
  }
  auto source = run::bind_source(*def, dataset, spec->streams);
  if (!source.ok()) return print_error(source.error()), 2;

  // One pass, never revisited: per-frame results are not cached (only the latest is kept).
  pipeline::SessionOptions one_pass;
  one_pass.cache_frames = false;
  pipeline::Session session(def, *source, one_pass);
  if (auto issues = session.set_params(*values); !issues.empty()) {
    return print_error("parameter '" + issues[0].key + "': " + issues[0].message), 2;
  }
  // Pose-graph corrections are an input of the pipeline's step, not a change of its products.
  session.set_input(kPoseGraphEditsInput, edit::pose_graph_edits_product(spec->edits));
  attach_progress(session.context(), opt.quiet);
  cancel_on_signals(session.context());
  const auto t0 = std::chrono::steady_clock::now();
  const pipeline::RunOutcome outcome = session.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto h0 = std::chrono::steady_clock::now();
  const auto input_hash = pipeline::file_hash_text(input);  // one pass over the input, used twice
  const double hash_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - h0).count();
  const std::string input_xxh3 = input_hash.ok() ? *input_hash : "";
  std::map<std::string, std::string> hashes;
  if (!input.empty()) hashes[input] = input_xxh3;
  const auto provenance = run::make_provenance(*def, session.params(), hashes);
  std::vector<ReportProduct> written;
  int rc = 0;
  pipeline::ProductMap products = session.products();
  for (const auto& o : edit::apply_edits(products, spec->edits)) {
    if (!o.applied) std::cerr << "agrimap-cli: warning: " << edit::outcome_message(o) << "\n";
  }
  const std::vector<std::string> exports = spec->export_names();
  nlohmann::json export_ms = nlohmann::json::object();  // per product, for report.json
  if (outcome.state == pipeline::RunState::kDone) {
    for (const auto& name : exports) {
      const auto e0 = std::chrono::steady_clock::now();
      auto it = products.find(name);
      if (it == products.end()) {
        print_error("pipeline '" + def->id + "' made no product '" + name + "'");
        rc = 1;
        continue;
      }
      auto files = run::export_product(it->second, name, opt.out, provenance, session.context(),
                                       spec->formats);
      if (!files.ok()) {
        print_error(files.error());
        rc = 1;
        continue;
      }
      if (files->empty() && !opt.quiet) {
        std::cerr << "agrimap-cli: " << name << ": none of its formats chosen, not written\n";
      }
      for (const auto& f : *files) written.push_back({name, f, it->second.type_name()});
      export_ms[name] =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - e0).count();
    }
  }
  auto report = make_report(session, outcome, {{input, input_xxh3}}, written, wall);
  report["export_ms"] = export_ms;  // what the run's wall time leaves out
  report["input_hash_ms"] = hash_ms;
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
    // The finished run: every parameter value (with a preset: its name and what differs from
    // it), the exports written.
    run::RunSpec saved = *spec;
    saved.values = session.params();
    saved.sets.clear();
    saved.exports = exports;
    if (auto s = run::save_project(saved, opt.save_project); !s.ok()) {
      return print_error(s.error()), 1;
    }
  }
  if (!opt.quiet) std::cerr << "agrimap-cli: wrote " << report_path << "\n";
  return rc;
}

Subcommand add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run a pipeline on a file or a project headless");
  cmd->add_option("project", opt->project, "Project file (.json)");
  cmd->add_option("--pipeline", opt->pipeline, "Pipeline id (see `plugins`)");
  cmd->add_option("--input", opt->input,
                  "Input file (PCD, PLY, KITTI .bin, ...); with a project: replaces its input");
  cmd->add_option("--preset", opt->preset,
                  "Named parameter set of the pipeline (see `plugins`), applied before --set");
  cmd->add_option("--set", opt->sets, "Parameter override key=value (repeatable)");
  cmd->add_option("--stream", opt->streams, "Input binding input=stream (repeatable)");
  cmd->add_option("--formats", opt->formats,
                  "File formats to write, comma-separated: FORMAT (pcd, ply, las, bag, pgm, tif, "
                  "tum, csv, geojson) for every product that has it, or PRODUCT.FORMAT; "
                  "default: every format (replaces a project's \"formats\")")
      ->delimiter(',');
  cmd->add_option("--out", opt->out, "Output folder for products and report.json")->required();
  cmd->add_option("--save-project", opt->save_project,
                  "Write the finished run as a project file (inputs with hashes)");
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress on stderr");
  return {cmd, [opt] { return run_command(*opt); }};
}

}  // namespace agrimap::cli
