#include "check_expect.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "eval/grid_labels.h"
#include "eval/trajectory.h"
#include "eval_inputs.h"
#include "model/trajectory.h"
#include "pipeline/suggest.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string beside(const std::string& file, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(file).parent_path() / path).string();
}

// The exported file of product `name` listed in report.json, or "".
std::string product_file(const json& report, const std::string& name, const std::string& ext) {
  const json products = report.value("products", json::array());
  for (const auto& p : products) {
    const std::string file = p.value("file", "");
    if (p.value("name", "") == name && fs::path(file).extension() == ext) return file;
  }
  return "";
}

void trajectory_metrics(const Expectations& e, const std::string& out, const json& report,
                        std::map<std::string, double>& m, std::vector<std::string>* problems) {
  const std::string file = product_file(report, "trajectory", ".tum");
  if (file.empty()) return problems->push_back("the run exported no trajectory (.tum)");
  auto ref = read_tum(e.trajectory);
  if (!ref.ok()) return problems->push_back(ref.error());
  auto est = read_tum((fs::path(out) / file).string());
  if (!est.ok()) return problems->push_back(est.error());
  auto align = eval::parse_alignment(e.align);
  if (!align.ok()) return problems->push_back("reference.align: " + align.error());
  eval::ApeOptions ape_opt;
  ape_opt.alignment = *align;
  ape_opt.association.max_diff = e.max_diff;
  auto ape = eval::compute_ape(*ref, *est, ape_opt);
  if (!ape.ok()) return problems->push_back("APE: " + ape.error());
  m["ape_rmse"] = ape->translation.rmse;
  m["ape_mean"] = ape->translation.mean;
  m["ape_max"] = ape->translation.max;
  m["ape_rotation_rmse"] = ape->rotation.rmse;
  eval::RpeOptions rpe_opt;
  rpe_opt.alignment = *align;
  rpe_opt.association.max_diff = e.max_diff;
  auto rpe = eval::compute_rpe(*ref, *est, rpe_opt);
  if (!rpe.ok()) return problems->push_back("RPE: " + rpe.error());
  m["rpe_rmse"] = rpe->translation.rmse;
  m["rpe_rotation_rmse"] = rpe->rotation.rmse;
}

void map_metrics(const Expectations& e, const std::string& out, const json& report,
                 std::map<std::string, double>& m, std::vector<std::string>* problems) {
  std::string file = product_file(report, "map", ".tif");
  if (file.empty()) file = product_file(report, "map", ".yaml");
  if (file.empty()) return problems->push_back("the run exported no map (.tif or .yaml)");
  auto grid = read_map_file((fs::path(out) / file).string());
  if (!grid.ok()) return problems->push_back(grid.error());
  auto labels = read_label_raster(e.labels);
  if (!labels.ok()) return problems->push_back(labels.error());
  eval::LabelCodes codes;
  if (!e.label_codes.empty()) {
    auto parsed = parse_label_codes(e.label_codes);
    if (!parsed.ok()) return problems->push_back("reference.label_codes: " + parsed.error());
    codes = *parsed;
  }
  eval::GridLabelOptions options;
  options.codes = codes;
  auto g = eval::compute_grid_label_metrics(*grid, *labels, options);
  if (!g.ok()) return problems->push_back("map against labels: " + g.error());
  m["miou"] = g->miou;
  m["accuracy"] = g->accuracy;
  m["precision"] = g->precision;
  m["recall"] = g->recall;
  m["f1"] = g->f1;
  m["f2"] = g->f2;
}

}  // namespace

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

Expected<Expectations> read_expectations(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path + ": no such file"};
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception& ex) {
    return Error{path + ": not JSON (" + std::string(ex.what()) + ")"};
  }
  if (!j.is_object() || !j.contains("agrimap_expect") || j["agrimap_expect"] != 1) {
    return Error{path + ": not an expectations file (needs \"agrimap_expect\": 1)"};
  }
  const std::vector<std::string> top{"agrimap_expect", "reference", "thresholds"};
  const std::vector<std::string> ref_keys{"trajectory", "align", "max_diff", "labels",
                                          "label_codes"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(top.begin(), top.end(), it.key()) == top.end()) {
      return Error{path + ": unknown key '" + it.key() + "'" +
                   pipeline::did_you_mean(it.key(), top)};
    }
  }
  Expectations e;
  try {
    const json ref = j.value("reference", json::object());
    for (auto it = ref.begin(); it != ref.end(); ++it) {
      if (std::find(ref_keys.begin(), ref_keys.end(), it.key()) == ref_keys.end()) {
        return Error{path + ": reference: unknown key '" + it.key() + "'" +
                     pipeline::did_you_mean(it.key(), ref_keys)};
      }
    }
    e.trajectory = beside(path, ref.value("trajectory", ""));
    e.align = ref.value("align", e.align);
    e.max_diff = ref.value("max_diff", e.max_diff);
    e.labels = beside(path, ref.value("labels", ""));
    e.label_codes = ref.value("label_codes", "");
  } catch (const json::exception& ex) {
    return Error{path + ": reference: " + ex.what()};
  }
  const json thresholds = j.value("thresholds", json::object());
  if (!thresholds.is_object() || thresholds.empty()) {
    return Error{path + ": 'thresholds' must be an object with at least one threshold"};
  }
  for (auto it = thresholds.begin(); it != thresholds.end(); ++it) {
    Threshold t;
    t.name = it.key();
    const auto n = t.name.size();
    if (n > 4 && (t.name.compare(n - 4, 4, "_max") == 0 || t.name.compare(n - 4, 4, "_min") == 0)) {
      t.metric = t.name.substr(0, n - 4);
      t.is_max = t.name.compare(n - 4, 4, "_max") == 0;
    } else {
      return Error{path + ": thresholds: '" + t.name + "' must end in _max or _min"};
    }
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>())) {
      return Error{path + ": thresholds: '" + t.name + "' must be a finite number"};
    }
    t.limit = it.value().get<double>();
    e.thresholds.push_back(t);
  }
  return e;
}

std::map<std::string, double> measure(const Expectations& e, const std::string& out,
                                      std::vector<std::string>* problems) {
  std::map<std::string, double> m;
  json report;
  std::ifstream in(fs::path(out) / "report.json");
  try {
    report = json::parse(in);
  } catch (const std::exception&) {
    problems->push_back((fs::path(out) / "report.json").string() + ": missing or not JSON");
    return m;
  }
  const json metrics = report.value("metrics", json::object());  // items() of a named object
  for (const auto& [key, value] : metrics.items()) {
    if (value.is_number()) m[key] = value.get<double>();
  }
  if (!e.trajectory.empty()) trajectory_metrics(e, out, report, m, problems);
  if (!e.labels.empty()) map_metrics(e, out, report, m, problems);
  return m;
}

std::vector<Verdict> judge(const Expectations& e, const std::map<std::string, double>& metrics,
                           const std::vector<std::string>& problems) {
  std::vector<std::string> known;
  for (const auto& [k, v] : metrics) known.push_back(k);
  for (const char* k :
       {"ape_rmse", "ape_mean", "ape_max", "ape_rotation_rmse", "rpe_rmse", "rpe_rotation_rmse",
        "miou", "accuracy", "precision", "recall", "f1", "f2"}) {
    known.push_back(k);
  }
  std::vector<Verdict> out;
  for (const auto& t : e.thresholds) {
    Verdict v;
    v.threshold = t;
    auto it = metrics.find(t.metric);
    if (it == metrics.end()) {
      v.reason = t.name + ": metric '" + t.metric + "' was not measured";
      const std::string close = pipeline::closest_name(t.metric, known);
      if (!close.empty() && close != t.metric) {
        v.reason += " (did you mean '" + close + "'?)";
      } else if (!problems.empty()) {
        v.reason += " (" + problems.front() + ")";
      }
      out.push_back(v);
      continue;
    }
    v.measured = true;
    v.value = it->second;
    v.pass = t.is_max ? v.value <= t.limit : v.value >= t.limit;
    v.reason = t.metric + " " + format_number(v.value) +
               (v.pass ? (t.is_max ? " <= " : " >= ") : (t.is_max ? " > " : " < ")) +
               format_number(t.limit) + " (" + t.name + ")";
    out.push_back(v);
  }
  return out;
}

}  // namespace agrimap::cli
