// Per-point ground-filter metrics of the maize-LOAM paper (Section 3.1, Table 3). Ground is the
// positive class: TP ground points found as ground, FP points called ground that are not,
// TN maize (non-ground) points kept as non-ground, FN ground points missed.
//   R = TP / (TP + FN),  P = TP / (TP + FP),  AP = (TP + TN) / (TP + FP + TN + FN).
// The paper names (TP + TN) / N "average precision"; it is the overall accuracy, not the area
// under a precision-recall curve, and is reported as `ap` under the paper's name.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::eval {

// Point counts of the confusion matrix, ground positive.
struct GroundFilterCounts {
  std::size_t tp = 0, fp = 0, tn = 0, fn = 0;
  std::size_t total() const { return tp + fp + tn + fn; }
};

// Table 3 metrics of pooled counts.
struct GroundFilterMetrics {
  double precision = 0.0;  // P [0, 1]
  double recall = 0.0;     // R [0, 1]
  double ap = 0.0;         // the paper's AP = (TP + TN) / N [0, 1]
  double f1 = 0.0;         // 2 P R / (P + R), not in the paper
  GroundFilterCounts counts;
  std::vector<std::string> warnings;  // an undefined ratio is reported as 0 with a warning
};

// Adds one frame's labels (true = ground) to `counts`; the lists must have equal length.
Status accumulate_ground_labels(const std::vector<bool>& predicted_ground,
                                const std::vector<bool>& true_ground, GroundFilterCounts* counts);
// Metrics of pooled counts (e.g. over the paper's 10 frames per growth stage).
GroundFilterMetrics ground_filter_metrics(const GroundFilterCounts& counts);
// One frame: the two lists must have equal length and not be empty.
Expected<GroundFilterMetrics> compute_ground_filter_metrics(
    const std::vector<bool>& predicted_ground, const std::vector<bool>& true_ground);
// Per-point labels from the indices of the points a filter called ground; errors on an index
// >= point_count.
Expected<std::vector<bool>> labels_from_indices(std::size_t point_count,
                                                const std::vector<int>& ground_indices);

}  // namespace agrimap::eval
