// A predicted drivable / non-drivable grid against a label raster, with the metrics of the UAV
// orchard-lane paper (Section 2.6 and Table 3): accuracy, mIoU, F1, F2 and RMSE.
//
// Labels have five classes, sorted into two macro classes (paper Section 3.2): drivable =
// {drivable, crop row}, non-drivable = {crops, other vegetation, obstacle}. Non-drivable is the
// positive class (the paper's false positives are overestimated crops, Fig. 5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::eval {

enum class LabelClass : std::uint8_t {
  kUnlabelled = 0,
  kDrivable,  // grass, lanes, paths
  kCropRow,   // space planned for crops, empty when surveyed
  kCrops,
  kOtherVegetation,  // non-traversable vegetation such as trees
  kObstacle,         // fences, poles, anything else
};
// Macro class: true for drivable and crop row.
bool is_drivable(LabelClass label);

// Raster of label codes (one byte per cell, row-major as OccupancyGrid).
struct LabelRaster {
  GridGeometry geometry;
  std::vector<std::uint8_t> codes;
};

// Code -> class; codes not listed are unlabelled and ignored. Default codes 1..5 in the order
// of LabelClass.
struct LabelCodes {
  std::map<int, LabelClass> classes = {{1, LabelClass::kDrivable},
                                       {2, LabelClass::kCropRow},
                                       {3, LabelClass::kCrops},
                                       {4, LabelClass::kOtherVegetation},
                                       {5, LabelClass::kObstacle}};
  LabelClass classify(std::uint8_t code) const;
};

// Per-cell macro class: 1 non-drivable, 0 drivable, kUnknown not known.
struct BinaryMask {
  static constexpr std::uint8_t kUnknown = 255;
  GridGeometry geometry;
  std::vector<std::uint8_t> values;
  // Value at a map-frame point [m], kUnknown outside.
  std::uint8_t value_at(const Eigen::Vector2d& p_map) const;
};
BinaryMask non_drivable_mask(const LabelRaster& labels, const LabelCodes& codes = {});
// Occupied (value >= occupied_threshold [%]) is non-drivable; unknown cells (-1) stay unknown.
BinaryMask non_drivable_mask(const OccupancyGrid& grid, int occupied_threshold = 65);

// What an unknown (-1) predicted cell counts as.
enum class UnknownCells { kExclude, kDrivable, kNonDrivable };

// How predicted cells are turned into macro classes and label codes into classes.
struct GridLabelOptions {
  int occupied_threshold = 65;  // [%] predicted non-drivable when value >= this
  UnknownCells unknown = UnknownCells::kExclude;
  LabelCodes codes;
};

// Cell counts of the binary confusion matrix.
struct BinaryConfusion {
  std::size_t tp = 0, fp = 0, tn = 0, fn = 0;  // positive = non-drivable
  std::size_t total() const { return tp + fp + tn + fn; }
};

// Table 3 metrics over the evaluated cells, plus what was left out and why.
struct GridLabelMetrics {
  double accuracy = 0.0;          // (TP + TN) / N
  double iou_non_drivable = 0.0;  // TP / (TP + FP + FN)
  double iou_drivable = 0.0;      // TN / (TN + FN + FP)
  double miou = 0.0;              // mean of the defined IoUs (of classes present)
  double precision = 0.0;         // TP / (TP + FP)
  double recall = 0.0;            // TP / (TP + FN)
  double f1 = 0.0;                // F-beta, beta = 1
  double f2 = 0.0;                // F-beta, beta = 2 (recall weighted higher)
  // sqrt(mean((p - y)^2)) over evaluated cells, y in {0, 1} the label's macro class, p the
  // binary prediction; the paper names RMSE without a formula, and for binary maps it is
  // sqrt(1 - accuracy).
  double rmse = 0.0;
  // The same with p = occupancy value / 100 (soft prediction; unknown cells as chosen).
  double rmse_probability = 0.0;
  BinaryConfusion confusion;
  std::size_t evaluated = 0;           // labelled cells compared
  std::size_t unlabelled = 0;          // label cells with an unlisted code
  std::size_t unknown_predicted = 0;   // labelled cells predicted unknown (see options)
  std::size_t outside_prediction = 0;  // labelled cells outside the predicted grid (excluded)
  std::vector<std::string> warnings;   // e.g. an undefined ratio reported as 0
};

// Every labelled cell of `labels` is compared with the predicted cell under its centre, so
// both rasters may differ in geometry (identical geometry compares cell by cell). Errors: an
// invalid grid, a label raster whose size does not match its geometry, or nothing to compare.
Expected<GridLabelMetrics> compute_grid_label_metrics(const OccupancyGrid& predicted,
                                                      const LabelRaster& labels,
                                                      const GridLabelOptions& options = {});

// F-beta score from precision and recall; 0 when both are 0.
double f_beta(double precision, double recall, double beta);

}  // namespace agrimap::eval
