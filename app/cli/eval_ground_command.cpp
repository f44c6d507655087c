// `agrimap-cli eval ground`: per-point predicted against true ground labels, with the maize
// paper's precision, recall and AP (core/eval/ground_filter).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "eval/ground_filter.h"
#include "eval_inputs.h"

namespace agrimap::cli {
namespace {

// `eval ground`: per-point predicted against true ground labels.
struct EvalGroundOptions {
  std::string pred, truth;              // LAS / PCD / PLY; truth defaults to pred
  std::string pred_field, truth_field;  // PCD/PLY field; default label (LAS: classification)
  std::vector<int> ground_classes;      // default {2} for LAS, {1} otherwise
  bool json = false;
};

int eval_ground_command(const EvalGroundOptions& o) {
  const std::string truth = o.truth.empty() ? o.pred : o.truth;
  auto field_of = [](const std::string& path, const std::string& given) {
    if (!given.empty()) return given;
    return is_las_file(path) ? std::string("classification") : std::string("label");
  };
  const std::string pred_field = field_of(o.pred, o.pred_field);
  const std::string truth_field = field_of(truth, o.truth_field);
  if (o.truth.empty() && pred_field == truth_field) {
    return print_error(
               "eval ground on one file needs --pred-field and --truth-field naming two "
               "fields (or give --truth FILE)"),
           2;
  }
  std::vector<int> pred_classes = o.ground_classes, truth_classes = o.ground_classes;
  if (pred_classes.empty()) pred_classes = {is_las_file(o.pred) ? 2 : 1};
  if (truth_classes.empty()) truth_classes = {is_las_file(truth) ? 2 : 1};

  auto predicted = read_ground_labels(o.pred, pred_field, pred_classes);
  if (!predicted.ok()) return print_error(predicted.error()), 2;
  auto expected = read_ground_labels(truth, truth_field, truth_classes);
  if (!expected.ok()) return print_error(expected.error()), 2;
  if (predicted->size() != expected->size()) {
    return print_error(o.pred + " has " + std::to_string(predicted->size()) + " points but " +
                       truth + " has " + std::to_string(expected->size())),
           2;
  }
  auto m = eval::compute_ground_filter_metrics(*predicted, *expected);
  if (!m.ok()) return print_error(o.pred + ": " + m.error()), 1;

  if (o.json) {
    std::cout << nlohmann::json{{"predicted",
                                 {{"file", o.pred},
                                  {"field", pred_field},
                                  {"ground_classes", pred_classes}}},
                                {"truth",
                                 {{"file", truth},
                                  {"field", truth_field},
                                  {"ground_classes", truth_classes}}},
                                {"points", m->counts.total()},
                                {"precision", m->precision},
                                {"recall", m->recall},
                                {"ap", m->ap},
                                {"f1", m->f1},
                                {"counts",
                                 {{"tp", m->counts.tp},
                                  {"fp", m->counts.fp},
                                  {"tn", m->counts.tn},
                                  {"fn", m->counts.fn}}},
                                {"warnings", m->warnings}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("%zu points: precision %.4f  recall %.4f  AP %.4f  F1 %.4f\n", m->counts.total(),
              m->precision, m->recall, m->ap, m->f1);
  std::printf("TP %zu  FP %zu  TN %zu  FN %zu\n", m->counts.tp, m->counts.fp, m->counts.tn,
              m->counts.fn);
  print_warnings(m->warnings);
  return 0;
}

}  // namespace

Subcommand add_eval_ground_command(CLI::App& parent) {
  auto ground = std::make_shared<EvalGroundOptions>();
  auto* cmd = parent.add_subcommand(
      "ground", "Per-point ground labels against the truth (precision, recall, AP)");
  cmd->add_option("--pred", ground->pred, "Predicted labels: .las, .pcd or .ply")->required();
  cmd->add_option("--truth", ground->truth, "True labels (default: the --pred file)");
  cmd->add_option("--pred-field", ground->pred_field, "PCD/PLY field (default label)");
  cmd->add_option("--truth-field", ground->truth_field, "PCD/PLY field (default label)");
  cmd->add_option("--ground-class", ground->ground_classes,
                  "Ground class values (default 2 for LAS, 1 for PCD/PLY)")
      ->delimiter(',');
  cmd->add_flag("--json", ground->json, "Machine-readable output");
  return {cmd, [ground] { return eval_ground_command(*ground); }};
}

}  // namespace agrimap::cli
