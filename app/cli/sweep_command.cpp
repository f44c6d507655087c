// `agrimap-cli sweep PROJECT --vary key=v1,v2 ... --out DIR`: the grid of settings x
// recordings (sweep_grid.h), N cells at once as separate `agrimap-cli run` processes, resumable;
// then sweep.csv, plots and the best setting (sweep_report.h). `--slurm` writes the grid as a
// Slurm job array instead of running it; `--collect DIR` gathers a grid's results.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cancel.h"
#include "check_expect.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "pipeline/registry.h"
#include "process_pool.h"
#include "run/run_spec.h"
#include "sweep_report.h"
#include "sweep_slurm.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string project, inputs, expect, best, out, collect;
  std::vector<std::string> vary;
  int jobs = 0;  // 0: the core count
  bool slurm = false, quiet = false;
};

// The grid the flags describe, every key and value checked against the pipeline before any
// cell runs (the errors of `run --set`, with "did you mean").
Expected<SweepGrid> make_grid(const SweepOptions& o) {
  if (o.vary.empty()) return Error{"sweep needs at least one --vary key=v1,v2,..."};
  pipeline::PluginRegistry registry;
  registry.load_installed();
  warn_plugin_failures(registry);
  auto spec = open_project_file(o.project, registry);
  if (!spec.ok()) return Error{spec.error()};
  SweepGrid g;
  g.project = fs::absolute(o.project).string();
  g.best = o.best;
  if (!o.expect.empty()) g.expect = fs::absolute(o.expect).string();
  for (const auto& text : o.vary) {
    auto v = parse_vary(text);
    if (!v.ok()) return Error{v.error()};
    for (const auto& seen : g.vary) {
      if (seen.key == v->key) return Error{"--vary " + v->key + ": given twice"};
    }
    for (const auto& value : v->values) {
      run::RunSpec one = *spec;
      one.sets = {v->key + "=" + value};
      if (auto r = run::resolve_params(one); !r.ok()) {
        const std::string e = r.error();
        return Error{e.rfind("--set ", 0) == 0 ? "--vary " + e.substr(6) : e};
      }
    }
    g.vary.push_back(*v);
  }
  if (o.inputs.empty()) {
    g.inputs = {fs::absolute(spec->input()).string()};
  } else {
    auto found = expand_inputs(o.inputs);
    if (!found.ok()) return Error{found.error()};
    g.inputs = *found;
  }
  for (const auto& input : g.inputs) {
    if (g.expect.empty()) break;
    if (auto e = read_expectations(expect_file(g, input)); !e.ok()) return Error{e.error()};
  }
  g.cells = make_cells(g.inputs, g.vary);
  return g;
}

// DIR/sweep.json: a new sweep, or the same project again (a restart).
Status write_grid(const SweepGrid& g, const std::string& out) {
  std::error_code ec;
  fs::create_directories(fs::path(out) / "cells", ec);
  if (ec) return Error{"--out " + out + ": cannot create the folder (" + ec.message() + ")"};
  if (auto old = read_grid(out); old.ok() && old->project != g.project) {
    return Error{"--out " + out + ": holds a sweep of " + old->project + "; use another folder"};
  }
  return io::write_file_atomically((fs::path(out) / "sweep.json").string(),
                                   grid_to_json(g).dump(2) + "\n");
}

std::string clock_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

// Runs the unfinished cells, `jobs` at once; 130 when cancelled (the cells in flight are
// stopped and run again next time), 1 when a cell could not be started.
int run_cells(const SweepGrid& g, const std::string& out, int jobs, bool quiet) {
  const std::string cli = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    if (!cell_done(out, g.cells[i])) todo.push_back(i);
  }
  const std::size_t total = g.cells.size(), earlier = total - todo.size();
  std::cerr << "agrimap-cli: sweep: " << total << " cells, " << earlier << " finished earlier, "
            << todo.size() << " to run, " << jobs << " at once\n";
  ProcessPool pool(jobs);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0, finished = 0, failed = 0;  // Ctrl-C: the children get SIGTERM
  while (next < todo.size() || pool.running() > 0 || cancel_requested()) {
    if (cancel_requested()) {
      pool.kill_all();
      print_error("cancelled: " + std::to_string(earlier + finished) + " of " +
                  std::to_string(total) + " cells finished; run the same command to resume");
      return 130;
    }
    while (next < todo.size() && !pool.full()) {
      const Cell& c = g.cells[todo[next]];
      std::error_code ec;
      fs::create_directories(cell_dir(out, c), ec);
      fs::remove(fs::path(cell_dir(out, c)) / "report.json", ec);  // a cancelled run's
      const Job job{cell_argv(cli, g, out, c), (fs::path(cell_dir(out, c)) / "cell.log").string()};
      if (auto s = pool.start(static_cast<int>(todo[next]), job); !s.ok()) {
        return print_error(s.error()), 1;
      }
      ++next;
    }
    for (const auto& [tag, code] : pool.reap()) {
      ++finished;
      if (code != 0 || !cell_done(out, g.cells[tag])) {
        ++failed;
        std::cerr << "agrimap-cli: sweep: cell " << g.cells[tag].id << " failed (exit " << code
                  << "), see " << cell_dir(out, g.cells[tag]) << "/cell.log\n";
      }
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = elapsed / finished * (todo.size() - finished);
      if (!quiet || finished == todo.size()) {
        std::cerr << "agrimap-cli: sweep: " << earlier + finished << "/" << total << " cells done ("
                  << failed << " failed), " << pool.running() << " running, elapsed "
                  << clock_text(elapsed) << ", ETA " << clock_text(eta) << "\n";
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

int sweep_command(const SweepOptions& o) {
  if (!o.collect.empty()) {
    auto g = read_grid(o.collect);
    if (!g.ok()) return print_error(g.error()), 2;
    if (!o.best.empty()) g->best = o.best;
    return write_sweep_results(*g, o.collect, o.quiet);
  }
  if (o.project.empty() || o.out.empty()) {
    return print_error("sweep needs a project file and --out DIR (or --collect DIR)"), 2;
  }
  if (o.jobs < 0) return print_error("--jobs must be at least 1"), 2;
  pipeline::Context signals;  // Ctrl-C sets it (from here on: plugins load slowly)
  cancel_on_signals(signals);
  auto g = make_grid(o);
  if (!g.ok()) return print_error(g.error()), 2;
  if (auto s = write_grid(*g, o.out); !s.ok()) return print_error(s.error()), 2;
  const std::string cli = fs::read_symlink("/proc/self/exe").string();
  if (o.slurm) {
    const std::string path = (fs::path(o.out) / "sweep.slurm").string();
    if (auto s = io::write_file_atomically(path, slurm_script(cli, *g, o.out, o.jobs)); !s.ok()) {
      return print_error(s.error()), 1;
    }
    fs::permissions(path, fs::perms::owner_exec, fs::perm_options::add);
    std::cout << "wrote " << path << " (" << g->cells.size() << " array tasks): sbatch " << path
              << ", then agrimap-cli sweep --collect " << o.out << "\n";
    return 0;
  }
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency());
  const int rc = run_cells(*g, o.out, jobs > 0 ? jobs : 1, o.quiet);
  if (rc != 0) return rc;
  return write_sweep_results(*g, o.out, o.quiet);
}

}  // namespace

Subcommand add_sweep_command(CLI::App& app) {
  auto opt = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run a project over a grid of parameter values and recordings, in parallel");
  cmd->add_option("project", opt->project, "Project file (.json)");
  cmd->add_option("--vary", opt->vary, "Parameter and its values key=v1,v2,... (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--inputs", opt->inputs, "Recordings to run on (a glob; default the project's)");
  cmd->add_option("--jobs,-j", opt->jobs, "Cells at once (default: the core count)");
  cmd->add_option("--out", opt->out, "Output folder: cells/, sweep.csv, plots/, best.agrimap.json");
  cmd->add_option(
      "--expect", opt->expect,
      "Expectations file (as `check`; {stem}: each recording's): adds ape_*, miou, ...");
  cmd->add_option("--best", opt->best,
                  "METRIC[:min|max] choosing best.agrimap.json (default ape_rmse, else miou)");
  cmd->add_flag("--slurm", opt->slurm, "Write DIR/sweep.slurm (a job array) instead of running");
  cmd->add_option("--collect", opt->collect,
                  "Gather the results of the sweep in this folder (after --slurm)");
  cmd->add_flag("--quiet,-q", opt->quiet, "Only the final progress line on stderr");
  return {cmd, [opt] { return sweep_command(*opt); }};
}

}  // namespace agrimap::cli
