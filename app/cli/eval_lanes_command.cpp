// `agrimap-cli eval lanes`: a path against reference centre lanes (MAE, RMSE; UAV paper
// Table 5) and, for a tool width, its relative area of collision rAoC against the
// non-drivable cells of a label raster (Table 4, formulas 4-5). core/eval/path_metrics.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <limits>

#include "commands.h"
#include "eval/path_metrics.h"
#include "eval_inputs.h"

namespace agrimap::cli {
namespace {

// `eval lanes`: a path against reference lanes (MAE, RMSE) and a label mask (rAoC).
struct EvalLanesOptions {
  std::string path;    // GeoJSON lines, CSV x,y or TUM
  std::string ref;     // GeoJSON reference centre lanes, optional
  std::string labels;  // label raster for rAoC, optional
  std::string label_codes;
  double tool_width = 0.0;  // [m] rAoC tool (disc) diameter
  double raoc_resolution = 0.02;
  bool outside_collides = false;
  double spacing = 0.10;       // [m]
  double max_distance = -1.0;  // [m] < 0: no limit
  bool json = false;
};

int eval_lanes_command(const EvalLanesOptions& o) {
  const bool raoc_wanted = o.tool_width > 0.0 || !o.labels.empty();
  if (o.ref.empty() && !raoc_wanted) {
    return print_error("eval lanes needs --ref LANES and/or --tool-width W with --labels RASTER"),
           2;
  }
  if (raoc_wanted && (o.labels.empty() || !(o.tool_width > 0.0))) {
    return print_error("rAoC needs both --tool-width W (> 0 m) and --labels RASTER"), 2;
  }
  auto paths = read_path_file(o.path);
  if (!paths.ok()) return print_error(paths.error()), 2;

  nlohmann::json out = {{"path", o.path}};
  std::vector<std::string> warnings;
  if (!o.ref.empty()) {
    auto lanes = read_path_file(o.ref);
    if (!lanes.ok()) return print_error(lanes.error()), 2;
    eval::LaneDeviationOptions options;
    options.sample_spacing = o.spacing;
    if (o.max_distance >= 0.0) options.max_distance = o.max_distance;
    auto d = eval::compute_lane_deviation(*paths, *lanes, options);
    if (!d.ok()) return print_error(d.error()), 1;
    out["deviation"] = {{"reference", o.ref},
                        {"mae_m", d->mae},
                        {"rmse_m", d->rmse},
                        {"distance_m", stats_json(d->distances)},
                        {"samples", d->distances.count},
                        {"beyond_max_distance", d->beyond_max}};
    warnings.insert(warnings.end(), d->warnings.begin(), d->warnings.end());
  }
  if (raoc_wanted) {
    auto labels = read_label_raster(o.labels);
    if (!labels.ok()) return print_error(labels.error()), 2;
    eval::LabelCodes codes;
    if (!o.label_codes.empty()) {
      auto parsed = parse_label_codes(o.label_codes);
      if (!parsed.ok()) return print_error("--label-codes: " + parsed.error()), 2;
      codes = *parsed;
    }
    eval::RaocOptions options;
    options.resolution = o.raoc_resolution;
    options.outside_is_non_drivable = o.outside_collides;
    auto r =
        eval::compute_raoc(*paths, o.tool_width, eval::non_drivable_mask(*labels, codes), options);
    if (!r.ok()) return print_error(r.error()), 1;
    out["raoc"] = {{"labels", o.labels},
                   {"tool_width_m", o.tool_width},
                   {"raoc", r->raoc},
                   {"raoc_percent", 100.0 * r->raoc},
                   {"covered_area_m2", r->covered_area},
                   {"collision_area_m2", r->collision_area},
                   {"outside_area_m2", r->outside_area},
                   {"resolution_m", r->resolution}};
    warnings.insert(warnings.end(), r->warnings.begin(), r->warnings.end());
  }
  out["warnings"] = warnings;
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (out.contains("deviation")) {
    const auto& d = out["deviation"];
    std::printf("lane deviation: MAE %.4f m  RMSE %.4f m  max %.4f m (%zu samples)\n",
                d["mae_m"].get<double>(), d["rmse_m"].get<double>(),
                d["distance_m"]["max"].get<double>(), d["samples"].get<std::size_t>());
  }
  if (out.contains("raoc")) {
    const auto& r = out["raoc"];
    std::printf("rAoC (tool %.3f m): %.3f %%  (collision %.3f of %.3f m^2)\n", o.tool_width,
                r["raoc_percent"].get<double>(), r["collision_area_m2"].get<double>(),
                r["covered_area_m2"].get<double>());
  }
  print_warnings(warnings);
  return 0;
}

}  // namespace

Subcommand add_eval_lanes_command(CLI::App& parent) {
  auto lanes = std::make_shared<EvalLanesOptions>();
  auto* cmd = parent.add_subcommand(
      "lanes", "A path against reference lanes (MAE, RMSE) and a label raster (rAoC)");
  cmd->add_option("--path", lanes->path, "Path: GeoJSON lines, CSV with x,y or TUM")->required();
  cmd->add_option("--ref", lanes->ref, "Reference centre lanes (GeoJSON lines, CSV, TUM)");
  cmd->add_option("--tool-width", lanes->tool_width, "rAoC tool diameter w [m]");
  cmd->add_option("--labels", lanes->labels, "Label raster for rAoC (GeoTIFF)");
  cmd->add_option("--label-codes", lanes->label_codes, "code=class,... as for eval map");
  cmd->add_option("--raoc-resolution", lanes->raoc_resolution, "rAoC raster cell [m]");
  cmd->add_flag("--outside-collides", lanes->outside_collides,
                "Count area outside the labels as collision");
  cmd->add_option("--spacing", lanes->spacing, "Path sample spacing [m]");
  cmd->add_option("--max-distance", lanes->max_distance,
                  "Leave out samples farther from every lane [m]");
  cmd->add_flag("--json", lanes->json, "Machine-readable output");
  return {cmd, [lanes] { return eval_lanes_command(*lanes); }};
}

}  // namespace agrimap::cli
