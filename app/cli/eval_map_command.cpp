// `agrimap-cli eval map`: a map against a label raster (UAV paper Table 3, core/eval/
// grid_labels) and/or crop-row polygons (afpcp paper Fig. 10, core/eval/crop_row).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "eval/crop_row.h"
#include "eval/grid_labels.h"
#include "eval_inputs.h"

namespace agrimap::cli {
namespace {

// `eval map`: a map against a label raster and/or crop-row polygons.
struct EvalMapOptions {
  std::string map;                     // Nav2 .yaml or GeoTIFF
  std::string labels;                  // label raster (GeoTIFF), optional
  std::string label_codes;             // "code=class,...", empty: 1..5 drivable..obstacle
  std::string unknown = "exclude";     // exclude | drivable | non_drivable
  int occupied_threshold = 65;         // [%]
  std::string rows;                    // GeoJSON with row polygons, optional
  std::vector<std::string> row_flags;  // "x,y x,y x,y ..." each
  double bin_width = 0.0;              // [m] 0: the map resolution
  bool json = false;
};

using nlohmann::json;

Expected<eval::UnknownCells> parse_unknown(const std::string& s) {
  if (s == "exclude") return eval::UnknownCells::kExclude;
  if (s == "drivable") return eval::UnknownCells::kDrivable;
  if (s == "non_drivable") return eval::UnknownCells::kNonDrivable;
  return Error{"--unknown: expected exclude, drivable or non_drivable, not '" + s + "'"};
}

json labels_json(const std::string& path, const eval::GridLabelMetrics& m) {
  return {{"file", path},
          {"accuracy", m.accuracy},
          {"miou", m.miou},
          {"iou_drivable", m.iou_drivable},
          {"iou_non_drivable", m.iou_non_drivable},
          {"precision", m.precision},
          {"recall", m.recall},
          {"f1", m.f1},
          {"f2", m.f2},
          {"rmse", m.rmse},
          {"rmse_probability", m.rmse_probability},
          {"confusion",
           {{"tp", m.confusion.tp},
            {"fp", m.confusion.fp},
            {"tn", m.confusion.tn},
            {"fn", m.confusion.fn}}},
          {"evaluated_cells", m.evaluated},
          {"unlabelled_cells", m.unlabelled},
          {"unknown_predicted_cells", m.unknown_predicted},
          {"outside_prediction_cells", m.outside_prediction}};
}

json row_json(const std::string& name, const eval::CropRowMetrics& m) {
  return {{"name", name},
          {"occupied_cells", m.occupied_cells},
          {"polygon_cells", m.polygon_cells},
          {"row_length_m", m.row_length},
          {"max_gap_m", m.max_gap},
          {"polygon_length_m", m.polygon_length},
          {"axis", {m.axis.x(), m.axis.y()}}};
}

int eval_map_command(const EvalMapOptions& o) {
  if (o.labels.empty() && o.rows.empty() && o.row_flags.empty()) {
    return print_error("eval map needs --labels RASTER and/or --rows GEOJSON / --row POLYGON"), 2;
  }
  auto unknown = parse_unknown(o.unknown);
  if (!unknown.ok()) return print_error(unknown.error()), 2;
  if (o.occupied_threshold < 0 || o.occupied_threshold > 100) {
    return print_error("--occupied-threshold: must be in 0..100 %"), 2;
  }
  if (!(o.bin_width >= 0.0)) return print_error("--bin-width: must be at least 0 m"), 2;
  auto map = read_map_file(o.map);
  if (!map.ok()) return print_error(map.error()), 2;

  std::vector<NamedPolygon> rows;
  if (!o.rows.empty()) {
    auto read = read_row_polygons(o.rows);
    if (!read.ok()) return print_error(read.error()), 2;
    rows = std::move(*read);
  }
  for (std::size_t i = 0; i < o.row_flags.size(); ++i) {
    auto ring = parse_polygon_flag(o.row_flags[i]);
    if (!ring.ok()) return print_error("--row: " + ring.error()), 2;
    rows.push_back({"row_" + std::to_string(i), *ring});
  }

  json out = {{"map", o.map}};
  std::vector<std::string> warnings;
  if (!o.labels.empty()) {
    eval::GridLabelOptions options;
    options.occupied_threshold = o.occupied_threshold;
    options.unknown = *unknown;
    if (!o.label_codes.empty()) {
      auto codes = parse_label_codes(o.label_codes);
      if (!codes.ok()) return print_error("--label-codes: " + codes.error()), 2;
      options.codes = *codes;
    }
    auto labels = read_label_raster(o.labels);
    if (!labels.ok()) return print_error(labels.error()), 2;
    auto m = eval::compute_grid_label_metrics(*map, *labels, options);
    if (!m.ok()) return print_error(o.labels + ": " + m.error()), 1;
    out["labels"] = labels_json(o.labels, *m);
    warnings.insert(warnings.end(), m->warnings.begin(), m->warnings.end());
  }
  if (!rows.empty()) {
    eval::CropRowOptions options;
    options.occupied_threshold = o.occupied_threshold;
    options.bin_width = o.bin_width;
    out["rows"] = json::array();
    for (const auto& row : rows) {
      auto m = eval::compute_crop_row_metrics(*map, row.ring, options);
      if (!m.ok()) return print_error("row '" + row.name + "': " + m.error()), 1;
      out["rows"].push_back(row_json(row.name, *m));
      for (const auto& w : m->warnings) warnings.push_back("row '" + row.name + "': " + w);
    }
  }
  out["warnings"] = warnings;
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (out.contains("labels")) {
    const json& l = out["labels"];
    std::printf("labels %s: %zu cells evaluated\n", o.labels.c_str(),
                l["evaluated_cells"].get<std::size_t>());
    std::printf("  accuracy %.4f  mIoU %.4f  F1 %.4f  F2 %.4f  RMSE %.4f\n",
                l["accuracy"].get<double>(), l["miou"].get<double>(), l["f1"].get<double>(),
                l["f2"].get<double>(), l["rmse"].get<double>());
  }
  for (const auto& r : out.value("rows", json::array())) {
    std::printf("row %s: %zu occupied cells, row length %.3f m, max gap %.3f m\n",
                r["name"].get<std::string>().c_str(), r["occupied_cells"].get<std::size_t>(),
                r["row_length_m"].get<double>(), r["max_gap_m"].get<double>());
  }
  print_warnings(warnings);
  return 0;
}

}  // namespace

Subcommand add_eval_map_command(CLI::App& parent) {
  auto map = std::make_shared<EvalMapOptions>();
  auto* cmd = parent.add_subcommand(
      "map", "A map against a label raster (accuracy, mIoU, F1, F2, RMSE) and crop rows");
  cmd->add_option("--map", map->map, "Map: Nav2 .yaml (with its PGM) or GeoTIFF .tif")->required();
  cmd->add_option("--labels", map->labels, "Label raster (GeoTIFF), codes 1..5 by default");
  cmd->add_option("--label-codes", map->label_codes,
                  "code=class,... (drivable crop_row crops other_vegetation obstacle)");
  cmd->add_option("--unknown", map->unknown,
                  "Unknown map cells: exclude, drivable or non_drivable");
  cmd->add_option("--occupied-threshold", map->occupied_threshold,
                  "Occupied when value >= this [%]");
  cmd->add_option("--rows", map->rows, "GeoJSON with one Polygon per crop row");
  cmd->add_option("--row", map->row_flags, "Row polygon \"x,y x,y x,y ...\" (repeatable)");
  cmd->add_option("--bin-width", map->bin_width, "Bin along the row [m]; 0: map resolution");
  cmd->add_flag("--json", map->json, "Machine-readable output");
  return {cmd, [map] { return eval_map_command(*map); }};
}

}  // namespace agrimap::cli
