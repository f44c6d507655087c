#include "sweep_grid.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A folder name from what a user typed: letters, digits and ".-=" kept, the rest '_'.
std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '=' || c == '+';
    out += keep ? c : '_';
  }
  return out;
}

}  // namespace

Expected<Vary> parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    return Error{"--vary '" + text + "': expected key=v1,v2,..."};
  }
  Vary v{text.substr(0, eq), {}};
  std::string rest = text.substr(eq + 1);
  std::size_t at = 0;
  while (true) {
    const auto comma = rest.find(',', at);
    const std::string value = rest.substr(at, comma == std::string::npos ? comma : comma - at);
    if (value.empty()) return Error{"--vary '" + text + "': an empty value"};
    if (std::find(v.values.begin(), v.values.end(), value) != v.values.end()) {
      return Error{"--vary '" + text + "': value '" + value + "' twice"};
    }
    v.values.push_back(value);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return v;
}

std::vector<Cell> make_cells(const std::vector<std::string>& inputs,
                             const std::vector<Vary>& vary) {
  std::vector<Cell> cells;
  std::set<std::string> ids;
  for (const auto& input : inputs) {
    std::vector<std::size_t> index(vary.size(), 0);  // an odometer over the values
    while (true) {
      Cell c{"", input, {}};
      c.id = sanitize(fs::path(input).stem().string());
      for (std::size_t k = 0; k < vary.size(); ++k) {
        c.values[vary[k].key] = vary[k].values[index[k]];
        c.id += "__" + sanitize(vary[k].key + "=" + vary[k].values[index[k]]);
      }
      const std::string base = c.id;
      for (int n = 2; ids.count(c.id); ++n) c.id = base + "_" + std::to_string(n);
      ids.insert(c.id);
      cells.push_back(std::move(c));
      std::size_t k = vary.size();
      while (k > 0 && ++index[k - 1] == vary[k - 1].values.size()) index[--k] = 0;
      if (k == 0) break;
    }
  }
  return cells;
}

Expected<std::vector<std::string>> expand_inputs(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  for (std::size_t i = 0; rc == 0 && i < g.gl_pathc; ++i) {
    if (fs::is_regular_file(g.gl_pathv[i])) out.push_back(fs::absolute(g.gl_pathv[i]).string());
  }
  globfree(&g);
  if (out.empty()) return Error{"--inputs '" + pattern + "': matches no file"};
  std::sort(out.begin(), out.end());
  return out;
}

std::string expect_file(const SweepGrid& grid, const std::string& input) {
  std::string file = grid.expect;
  const std::string stem = fs::path(input).stem().string();
  for (auto at = file.find("{stem}"); at != std::string::npos; at = file.find("{stem}", at)) {
    file.replace(at, 6, stem);
    at += stem.size();
  }
  return file;
}

std::string cell_dir(const std::string& out, const Cell& cell) {
  return (fs::path(out) / "cells" / cell.id).string();
}

std::vector<std::string> cell_argv(const std::string& cli, const SweepGrid& grid,
                                   const std::string& out, const Cell& cell) {
  std::vector<std::string> argv{cli, "run", grid.project, "--input", cell.input};
  for (const auto& v : grid.vary) {
    argv.push_back("--set");
    argv.push_back(v.key + "=" + cell.values.at(v.key));
  }
  for (const char* s : {"--out", "", "-q"}) argv.push_back(s);
  argv[argv.size() - 2] = cell_dir(out, cell);
  return argv;
}

bool cell_done(const std::string& out, const Cell& cell) {
  std::ifstream in(fs::path(cell_dir(out, cell)) / "report.json");
  if (!in) return false;
  try {
    return json::parse(in).value("state", "") == "done";
  } catch (const std::exception&) {
    return false;  // cut short: not finished
  }
}

json grid_to_json(const SweepGrid& grid) {
  json vary = json::array(), cells = json::array();
  for (const auto& v : grid.vary) vary.push_back({{"key", v.key}, {"values", v.values}});
  for (const auto& c : grid.cells) {
    cells.push_back({{"id", c.id}, {"input", c.input}, {"values", c.values}});
  }
  return {
      {"agrimap_sweep", 1}, {"project", grid.project}, {"expect", grid.expect}, {"best", grid.best},
      {"vary", vary},       {"inputs", grid.inputs},   {"cells", cells}};
}

Expected<SweepGrid> read_grid(const std::string& out) {
  const std::string path = (fs::path(out) / "sweep.json").string();
  std::ifstream in(path);
  if (!in) return Error{path + ": no such file (not a sweep folder)"};
  try {
    const json j = json::parse(in);
    if (j.value("agrimap_sweep", 0) != 1) return Error{path + ": not a sweep file"};
    SweepGrid g;
    g.project = j.at("project").get<std::string>();
    g.expect = j.value("expect", "");
    g.best = j.value("best", "");
    for (const auto& v : j.at("vary")) {
      g.vary.push_back({v.at("key"), v.at("values").get<std::vector<std::string>>()});
    }
    g.inputs = j.at("inputs").get<std::vector<std::string>>();
    for (const auto& c : j.at("cells")) {
      g.cells.push_back(
          {c.at("id"), c.at("input"), c.at("values").get<std::map<std::string, std::string>>()});
    }
    return g;
  } catch (const std::exception& e) {
    return Error{path + ": " + e.what()};
  }
}

}  // namespace agrimap::cli
