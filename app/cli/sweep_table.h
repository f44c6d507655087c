// The results of a sweep: one row per cell (its report.json metrics, plus the reference
// metrics of `check` when the sweep has an expectations file), DIR/sweep.csv, and the best
// setting by one metric.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "model/expected.h"
#include "sweep_grid.h"

namespace agrimap::cli {

struct SweepRow {
  const Cell* cell = nullptr;
  std::string state;                      // report.json's "state"; "missing" without one
  std::map<std::string, double> metrics;  // empty unless done
  std::vector<std::string> problems;      // why a reference metric is missing
};

struct SweepTable {
  std::vector<SweepRow> rows;        // in the grid's order
  std::vector<std::string> metrics;  // every metric of any row, sorted
};

// Reads every cell's results under `out`.
SweepTable collect(const SweepGrid& grid, const std::string& out);

// sweep.csv: cell, input, state, each varied key, every metric (empty where a row has none).
std::string to_csv(const SweepGrid& grid, const SweepTable& table);

// `--best METRIC[:min|max]` ("" for the default: the first of ape_rmse (min), miou (max) that
// was measured). Direction by default: max for miou, accuracy, precision, recall, f1, f2 and
// *_per_s, else min.
struct BestBy {
  std::string metric;
  bool maximise = false;
};
Expected<BestBy> parse_best(const std::string& text, const SweepTable& table);

// The setting (varied key -> value) whose mean of `by` over the recordings is best, among the
// settings whose every cell finished; an error when none did.
struct Best {
  std::map<std::string, std::string> values;
  double mean = 0.0;
};
Expected<Best> best_setting(const SweepTable& table, const BestBy& by);

}  // namespace agrimap::cli
