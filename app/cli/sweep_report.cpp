#include "sweep_report.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "check_expect.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "pipeline/registry.h"
#include "run/run_spec.h"
#include "sweep_plot.h"
#include "sweep_table.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;

std::string file_name(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '_';
  return out;
}

// DIR/plots/<metric>__<key>.png: the metric's mean at each value of the key.
Status write_plots(const SweepGrid& grid, const SweepTable& table, const std::string& out) {
  const fs::path dir = fs::path(out) / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  for (const auto& metric : table.metrics) {
    for (const auto& v : grid.vary) {
      PlotSeries s{metric, v.key, v.values, {}};
      for (const auto& value : v.values) {
        double sum = 0.0;
        int n = 0;
        for (const auto& row : table.rows) {
          auto it = row.metrics.find(metric);
          if (row.cell->values.at(v.key) != value || it == row.metrics.end()) continue;
          if (std::isfinite(it->second)) sum += it->second, ++n;
        }
        s.y.push_back(n ? sum / n : NAN);
      }
      const auto path = dir / (file_name(metric) + "__" + file_name(v.key) + ".png");
      if (auto st = write_plot_png(s, path.string()); !st.ok()) return st;
    }
  }
  return {};
}

// The project with the best values: every parameter, as `run --save-project` writes.
Status write_best_project(const SweepGrid& grid, const std::map<std::string, std::string>& best,
                          const std::string& path) {
  pipeline::PluginRegistry registry;
  registry.load_installed();
  auto spec = open_project_file(grid.project, registry);
  if (!spec.ok()) return Error{spec.error()};
  for (const auto& [k, v] : best) spec->sets.push_back(k + "=" + v);
  auto values = run::resolve_params(*spec);
  if (!values.ok()) return Error{values.error()};
  spec->values = *values;
  spec->sets.clear();
  return run::save_project(*spec, path);
}

}  // namespace

int write_sweep_results(const SweepGrid& grid, const std::string& out, bool quiet) {
  const SweepTable table = collect(grid, out);
  const std::string csv = (fs::path(out) / "sweep.csv").string();
  if (auto s = io::write_file_atomically(csv, to_csv(grid, table)); !s.ok()) {
    return print_error(s.error()), 1;
  }
  if (auto s = write_plots(grid, table, out); !s.ok()) return print_error(s.error()), 1;
  std::size_t unfinished = 0;
  for (const auto& row : table.rows) {
    unfinished += row.state == "done" ? 0 : 1;
    for (const auto& p : row.problems) {
      std::cerr << "agrimap-cli: warning: cell " << row.cell->id << ": " << p << "\n";
    }
  }
  auto by = parse_best(grid.best, table);
  if (!by.ok()) {
    if (!grid.best.empty()) return print_error(by.error()), 2;
    std::cerr << "agrimap-cli: sweep: no best setting: " << by.error() << "\n";
  } else if (auto best = best_setting(table, *by); !best.ok()) {
    std::cerr << "agrimap-cli: sweep: no best setting: " << best.error() << "\n";
  } else {
    const std::string path = (fs::path(out) / "best.agrimap.json").string();
    if (auto s = write_best_project(grid, best->values, path); !s.ok()) {
      return print_error(s.error()), 1;
    }
    std::string setting;
    for (const auto& [k, v] : best->values) setting += (setting.empty() ? "" : " ") + k + "=" + v;
    std::cout << "best " << setting << ": " << by->metric << " " << format_number(best->mean)
              << (by->maximise ? " (max)" : " (min)") << "\n";
    if (!quiet) std::cerr << "agrimap-cli: wrote " << path << "\n";
  }
  if (!quiet) std::cerr << "agrimap-cli: wrote " << csv << "\n";
  if (unfinished) {
    print_error(std::to_string(unfinished) + " of " + std::to_string(table.rows.size()) +
                " cells did not finish (see their cell.log)");
    return 1;
  }
  return 0;
}

}  // namespace agrimap::cli
