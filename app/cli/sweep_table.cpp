#include "sweep_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "check_expect.h"
#include "pipeline/suggest.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string full_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

SweepTable collect(const SweepGrid& grid, const std::string& out) {
  SweepTable table;
  std::set<std::string> names;
  std::map<std::string, Expectations> expectations;  // by file; none: report.json's only
  for (const auto& cell : grid.cells) {
    SweepRow row{&cell, "missing", {}};
    const std::string dir = cell_dir(out, cell);
    std::ifstream in(fs::path(dir) / "report.json");
    if (in) {
      try {
        row.state = json::parse(in).value("state", "missing");
      } catch (const std::exception&) {
        row.state = "missing";  // cut short
      }
    }
    if (row.state == "done") {
      Expectations e;
      if (const std::string file = expect_file(grid, cell.input); !file.empty()) {
        if (!expectations.count(file)) {
          auto read = read_expectations(file);
          if (!read.ok()) row.problems.push_back(read.error());
          expectations[file] = read.ok() ? *read : Expectations{};
        }
        e = expectations[file];
      }
      row.metrics = measure(e, dir, &row.problems);
      for (const auto& [k, v] : row.metrics) names.insert(k);
    }
    table.rows.push_back(std::move(row));
  }
  table.metrics.assign(names.begin(), names.end());
  return table;
}

std::string to_csv(const SweepGrid& grid, const SweepTable& table) {
  std::string s = "cell,input,state";
  for (const auto& v : grid.vary) s += "," + csv_field(v.key);
  for (const auto& m : table.metrics) s += "," + csv_field(m);
  s += "\n";
  for (const auto& row : table.rows) {
    s += csv_field(row.cell->id) + "," + csv_field(row.cell->input) + "," + row.state;
    for (const auto& v : grid.vary) s += "," + csv_field(row.cell->values.at(v.key));
    for (const auto& m : table.metrics) {
      auto it = row.metrics.find(m);
      s += "," + (it == row.metrics.end() ? std::string() : full_number(it->second));
    }
    s += "\n";
  }
  return s;
}

Expected<BestBy> parse_best(const std::string& text, const SweepTable& table) {
  const auto has = [&](const std::string& m) {
    return std::find(table.metrics.begin(), table.metrics.end(), m) != table.metrics.end();
  };
  BestBy by;
  if (text.empty()) {
    for (const char* m : {"ape_rmse", "miou"}) {
      if (has(m)) return BestBy{m, std::string(m) == "miou"};
    }
    return Error{"no ape_rmse or miou was measured (give --expect with a reference, or --best)"};
  }
  const auto colon = text.rfind(':');
  by.metric = text.substr(0, colon);
  const std::string dir = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (dir.empty()) {
    const std::set<std::string> higher{"miou", "accuracy", "precision", "recall", "f1", "f2"};
    const auto n = by.metric.size();
    by.maximise = higher.count(by.metric) || (n > 6 && by.metric.compare(n - 6, 6, "_per_s") == 0);
  } else if (dir == "min" || dir == "max") {
    by.maximise = dir == "max";
  } else {
    return Error{"--best " + text + ": the direction must be min or max"};
  }
  if (!has(by.metric)) {
    return Error{"--best " + by.metric + ": no cell measured it" +
                 pipeline::did_you_mean(by.metric, table.metrics)};
  }
  return by;
}

Expected<Best> best_setting(const SweepTable& table, const BestBy& by) {
  using Setting = std::map<std::string, std::string>;
  std::map<Setting, std::pair<double, int>> sums;  // sum, count
  std::set<Setting> incomplete;
  std::vector<Setting> order;  // the grid's: a tie goes to the first
  for (const auto& row : table.rows) {
    if (std::find(order.begin(), order.end(), row.cell->values) == order.end()) {
      order.push_back(row.cell->values);
    }
    auto it = row.metrics.find(by.metric);
    if (it == row.metrics.end() || !std::isfinite(it->second)) {
      incomplete.insert(row.cell->values);
      continue;
    }
    auto& s = sums[row.cell->values];
    s.first += it->second;
    s.second += 1;
  }
  std::optional<Best> best;
  for (const auto& values : order) {
    if (incomplete.count(values) || !sums.count(values)) continue;
    const double mean = sums[values].first / sums[values].second;
    if (!best || (by.maximise ? mean > best->mean : mean < best->mean)) best = Best{values, mean};
  }
  if (!best) return Error{"no setting finished on every recording with " + by.metric};
  return *best;
}

}  // namespace agrimap::cli
