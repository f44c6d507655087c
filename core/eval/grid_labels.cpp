#include "eval/grid_labels.h"

#include <cmath>

namespace agrimap::eval {
namespace {

// num / den, or 0 with a warning naming the undefined ratio.
double ratio(std::size_t num, std::size_t den, const char* name, std::vector<std::string>* w) {
  if (den == 0) {
    w->push_back(std::string(name) + " is undefined (no cells in its denominator); reported as 0");
    return 0.0;
  }
  return static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

bool is_drivable(LabelClass label) {
  return label == LabelClass::kDrivable || label == LabelClass::kCropRow;
}

LabelClass LabelCodes::classify(std::uint8_t code) const {
  const auto it = classes.find(code);
  return it == classes.end() ? LabelClass::kUnlabelled : it->second;
}

std::uint8_t BinaryMask::value_at(const Eigen::Vector2d& p_map) const {
  const Eigen::Vector2i c = geometry.world_to_cell(p_map);
  if (!geometry.contains(c.x(), c.y()) || values.size() != geometry.cell_count()) return kUnknown;
  return values[geometry.index(c.x(), c.y())];
}

BinaryMask non_drivable_mask(const LabelRaster& labels, const LabelCodes& codes) {
  BinaryMask mask;
  mask.geometry = labels.geometry;
  mask.values.reserve(labels.codes.size());
  for (const std::uint8_t code : labels.codes) {
    const LabelClass c = codes.classify(code);
    mask.values.push_back(c == LabelClass::kUnlabelled ? BinaryMask::kUnknown
                                                       : (is_drivable(c) ? 0 : 1));
  }
  return mask;
}

BinaryMask non_drivable_mask(const OccupancyGrid& grid, int occupied_threshold) {
  BinaryMask mask;
  mask.geometry = grid.geometry;
  mask.values.reserve(grid.data.size());
  for (const std::int8_t v : grid.data) {
    mask.values.push_back(v < 0 ? BinaryMask::kUnknown : (v >= occupied_threshold ? 1 : 0));
  }
  return mask;
}

double f_beta(double precision, double recall, double beta) {
  const double b2 = beta * beta;
  const double den = b2 * precision + recall;
  return den > 0.0 ? (1.0 + b2) * precision * recall / den : 0.0;
}

Expected<GridLabelMetrics> compute_grid_label_metrics(const OccupancyGrid& predicted,
                                                      const LabelRaster& labels,
                                                      const GridLabelOptions& options) {
  if (!predicted.valid()) return Error{"predicted grid is invalid (size, resolution or values)"};
  if (labels.codes.size() != labels.geometry.cell_count() || !(labels.geometry.resolution > 0)) {
    return Error{"label raster size does not match its geometry"};
  }
  GridLabelMetrics m;
  double sq_binary = 0.0, sq_soft = 0.0;
  for (int cy = 0; cy < labels.geometry.height; ++cy) {
    for (int cx = 0; cx < labels.geometry.width; ++cx) {
      const LabelClass label = options.codes.classify(labels.codes[labels.geometry.index(cx, cy)]);
      if (label == LabelClass::kUnlabelled) {
        ++m.unlabelled;
        continue;
      }
      const Eigen::Vector2i c =
          predicted.geometry.world_to_cell(labels.geometry.cell_centre(cx, cy));
      if (!predicted.geometry.contains(c.x(), c.y())) {
        ++m.outside_prediction;
        continue;
      }
      const std::int8_t v = predicted.at(c.x(), c.y());
      double p_soft = v / 100.0;
      if (v < 0) {
        ++m.unknown_predicted;
        if (options.unknown == UnknownCells::kExclude) continue;
        p_soft = options.unknown == UnknownCells::kNonDrivable ? 1.0 : 0.0;
      }
      const bool pred_pos =
          v < 0 ? options.unknown == UnknownCells::kNonDrivable : v >= options.occupied_threshold;
      const bool true_pos = !is_drivable(label);
      BinaryConfusion& k = m.confusion;
      (pred_pos ? (true_pos ? k.tp : k.fp) : (true_pos ? k.fn : k.tn))++;
      const double y = true_pos ? 1.0 : 0.0;
      sq_binary += pred_pos != true_pos ? 1.0 : 0.0;
      sq_soft += (p_soft - y) * (p_soft - y);
    }
  }
  const BinaryConfusion& k = m.confusion;
  m.evaluated = k.total();
  if (m.evaluated == 0) {
    return Error{"no labelled cell overlaps a known predicted cell (" +
                 std::to_string(m.unlabelled) + " unlabelled, " +
                 std::to_string(m.outside_prediction) + " outside, " +
                 std::to_string(m.unknown_predicted) + " unknown)"};
  }
  m.accuracy = ratio(k.tp + k.tn, m.evaluated, "accuracy", &m.warnings);
  m.iou_non_drivable = ratio(k.tp, k.tp + k.fp + k.fn, "IoU non-drivable", &m.warnings);
  m.iou_drivable = ratio(k.tn, k.tn + k.fn + k.fp, "IoU drivable", &m.warnings);
  // A class absent from both rasters has no IoU and is left out of the mean.
  const bool nd_defined = k.tp + k.fp + k.fn > 0, d_defined = k.tn + k.fn + k.fp > 0;
  m.miou = nd_defined && d_defined ? 0.5 * (m.iou_non_drivable + m.iou_drivable)
                                   : (nd_defined ? m.iou_non_drivable : m.iou_drivable);
  m.precision = ratio(k.tp, k.tp + k.fp, "precision", &m.warnings);
  m.recall = ratio(k.tp, k.tp + k.fn, "recall", &m.warnings);
  m.f1 = f_beta(m.precision, m.recall, 1.0);
  m.f2 = f_beta(m.precision, m.recall, 2.0);
  m.rmse = std::sqrt(sq_binary / static_cast<double>(m.evaluated));
  m.rmse_probability = std::sqrt(sq_soft / static_cast<double>(m.evaluated));
  if (m.outside_prediction > 0) {
    m.warnings.push_back(std::to_string(m.outside_prediction) +
                         " labelled cells lie outside the predicted grid and were not compared");
  }
  return m;
}

}  // namespace agrimap::eval
