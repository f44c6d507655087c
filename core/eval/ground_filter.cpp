#include "eval/ground_filter.h"

namespace agrimap::eval {
namespace {

double ratio(std::size_t num, std::size_t den, const char* name, std::vector<std::string>* w) {
  if (den == 0) {
    w->push_back(std::string(name) + " is undefined (zero denominator); reported as 0");
    return 0.0;
  }
  return static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

Status accumulate_ground_labels(const std::vector<bool>& predicted_ground,
                                const std::vector<bool>& true_ground, GroundFilterCounts* counts) {
  if (predicted_ground.size() != true_ground.size()) {
    return Error{"ground labels differ in length: " + std::to_string(predicted_ground.size()) +
                 " predicted, " + std::to_string(true_ground.size()) + " true"};
  }
  for (std::size_t i = 0; i < true_ground.size(); ++i) {
    const bool p = predicted_ground[i], t = true_ground[i];
    (p ? (t ? counts->tp : counts->fp) : (t ? counts->fn : counts->tn))++;
  }
  return Status::Ok();
}

GroundFilterMetrics ground_filter_metrics(const GroundFilterCounts& counts) {
  GroundFilterMetrics m;
  m.counts = counts;
  m.precision = ratio(counts.tp, counts.tp + counts.fp, "precision", &m.warnings);
  m.recall = ratio(counts.tp, counts.tp + counts.fn, "recall", &m.warnings);
  m.ap = ratio(counts.tp + counts.tn, counts.total(), "AP", &m.warnings);
  const double pr = m.precision + m.recall;
  m.f1 = pr > 0.0 ? 2.0 * m.precision * m.recall / pr : 0.0;
  return m;
}

Expected<GroundFilterMetrics> compute_ground_filter_metrics(
    const std::vector<bool>& predicted_ground, const std::vector<bool>& true_ground) {
  GroundFilterCounts counts;
  const Status s = accumulate_ground_labels(predicted_ground, true_ground, &counts);
  if (!s) return Error{s.error()};
  if (counts.total() == 0) return Error{"no points to evaluate"};
  return ground_filter_metrics(counts);
}

Expected<std::vector<bool>> labels_from_indices(std::size_t point_count,
                                                const std::vector<int>& ground_indices) {
  std::vector<bool> labels(point_count, false);
  for (const int i : ground_indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= point_count) {
      return Error{"ground index " + std::to_string(i) + " is outside the cloud of " +
                   std::to_string(point_count) + " points"};
    }
    labels[static_cast<std::size_t>(i)] = true;
  }
  return labels;
}

}  // namespace agrimap::eval
