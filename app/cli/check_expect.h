// `agrimap-cli check`: the expectations file and how a finished run is measured against it.
//
//   {"agrimap_expect": 1,
//    "reference": {"trajectory": "ground_truth.tum", "align": "se2", "max_diff": 0.01,
//                  "labels": "labels.tif", "label_codes": "1=drivable,..."},
//    "thresholds": {"ape_rmse_max": 0.05, "miou_min": 0.9, "global_slam.loop_closures_min": 1}}
//
// A threshold is a metric name with `_max` or `_min`. Metrics: from the reference trajectory
// (ape_rmse, ape_mean, ape_max [m], ape_rotation_rmse [deg], rpe_rmse [m], rpe_rotation_rmse
// [deg], 1-frame RPE), from the label raster against the exported map (miou, accuracy,
// precision, recall, f1, f2), and every key of report.json's `metrics` (run.frames,
// trajectory.path_length_m, global_slam.loop_closures, ...). Paths are relative to the file.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::cli {

struct Threshold {
  std::string name;    // as written: "ape_rmse_max"
  std::string metric;  // "ape_rmse"
  bool is_max = true;  // metric <= limit; else metric >= limit
  double limit = 0.0;
};

struct Expectations {
  std::string trajectory;  // reference TUM, "" for none
  std::string align = "none";
  double max_diff = 0.01;  // [s]
  std::string labels;      // label raster, "" for none
  std::string label_codes;
  std::vector<Threshold> thresholds;  // in the file's order
};

// A measured value or limit as the verdicts print it (4 significant digits).
std::string format_number(double v);

// Errors name the file and the key.
Expected<Expectations> read_expectations(const std::string& path);

// One threshold checked: the measured value (absent: the metric could not be measured).
struct Verdict {
  Threshold threshold;
  bool measured = false;
  double value = 0.0;
  bool pass = false;
  std::string reason;  // one line: "ape_rmse 0.081 m > 0.05 (ape_rmse_max)"
};

// The metrics of the run in `out` (its report.json and exported products) that `e` needs.
// A metric it cannot compute (no trajectory exported, a reference that does not overlap)
// is missing, with the reason in `problems`.
std::map<std::string, double> measure(const Expectations& e, const std::string& out,
                                      std::vector<std::string>* problems);

// Every threshold against `metrics`; a missing metric fails with the reason, naming the
// closest known metric when the name looks misspelled.
std::vector<Verdict> judge(const Expectations& e, const std::map<std::string, double>& metrics,
                           const std::vector<std::string>& problems);

}  // namespace agrimap::cli
