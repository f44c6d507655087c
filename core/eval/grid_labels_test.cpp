#include "eval/grid_labels.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agrimap::eval {
namespace {

GridGeometry row_of(int n, double resolution = 1.0) {
  GridGeometry g;
  g.width = n;
  g.height = 1;
  g.resolution = resolution;
  return g;
}

OccupancyGrid predicted(const std::vector<int>& values) {
  OccupancyGrid grid = OccupancyGrid::make(row_of(static_cast<int>(values.size())));
  for (std::size_t i = 0; i < values.size(); ++i)
    grid.data[i] = static_cast<std::int8_t>(values[i]);
  return grid;
}

LabelRaster labels(const std::vector<std::uint8_t>& codes, double resolution = 1.0) {
  return {row_of(static_cast<int>(codes.size()), resolution), codes};
}

TEST(GridLabels, MacroClassesOfThePaper) {
  EXPECT_TRUE(is_drivable(LabelClass::kDrivable));
  EXPECT_TRUE(is_drivable(LabelClass::kCropRow));
  EXPECT_FALSE(is_drivable(LabelClass::kCrops));
  EXPECT_FALSE(is_drivable(LabelClass::kOtherVegetation));
  EXPECT_FALSE(is_drivable(LabelClass::kObstacle));
}

TEST(GridLabels, HandComputedConfusion) {
  // Codes 1 drivable, 2 crop row, 3 crops, 4 other vegetation, 5 obstacle.
  // Truth non-drivable (positive) on 5 cells, drivable on 5:  TP 3, FN 2, FP 1, TN 4.
  const auto m = compute_grid_label_metrics(predicted({100, 90, 65, 10, 0, 70, 0, 20, 30, 64}),
                                            labels({3, 4, 5, 3, 5, 1, 2, 1, 2, 1}));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->confusion.tp, 3u);
  EXPECT_EQ(m->confusion.fn, 2u);
  EXPECT_EQ(m->confusion.fp, 1u);
  EXPECT_EQ(m->confusion.tn, 4u);
  EXPECT_NEAR(m->accuracy, 0.7, 1e-12);
  EXPECT_NEAR(m->precision, 0.75, 1e-12);
  EXPECT_NEAR(m->recall, 0.6, 1e-12);
  EXPECT_NEAR(m->f1, 2 * 0.75 * 0.6 / 1.35, 1e-12);
  EXPECT_NEAR(m->f2, 5 * 0.75 * 0.6 / (4 * 0.75 + 0.6), 1e-12);  // 0.625
  EXPECT_NEAR(m->iou_non_drivable, 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(m->iou_drivable, 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(m->miou, 0.5 * (0.5 + 4.0 / 7.0), 1e-12);
  EXPECT_NEAR(m->rmse, std::sqrt(0.3), 1e-12);
  // Soft: (0^2 + .1^2 + .35^2 + .9^2 + 1^2 + .7^2 + 0 + .2^2 + .3^2 + .64^2) / 10.
  const double soft = 0.01 + 0.1225 + 0.81 + 1.0 + 0.49 + 0.04 + 0.09 + 0.4096;
  EXPECT_NEAR(m->rmse_probability, std::sqrt(soft / 10.0), 1e-12);
}

TEST(GridLabels, UnknownAndUnlabelledCells) {
  const OccupancyGrid p = predicted({-1, 100, 0, -1});
  const LabelRaster l = labels({3, 3, 0, 1});  // code 0 is unlabelled
  auto m = compute_grid_label_metrics(p, l);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->evaluated, 1u);
  EXPECT_EQ(m->unlabelled, 1u);
  EXPECT_EQ(m->unknown_predicted, 2u);
  GridLabelOptions o;
  o.unknown = UnknownCells::kNonDrivable;
  m = compute_grid_label_metrics(p, l, o);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->confusion.tp, 2u);
  EXPECT_EQ(m->confusion.fp, 1u);
  EXPECT_NEAR(m->miou, (2.0 / 3.0 + 0.0) / 2.0, 1e-12);
}

TEST(GridLabels, OnlyOneClassPresentUsesItsIoU) {
  const auto m = compute_grid_label_metrics(predicted({0, 0}), labels({1, 2}));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_DOUBLE_EQ(m->accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m->miou, 1.0);
  EXPECT_FALSE(m->warnings.empty());  // precision / recall undefined
}

TEST(GridLabels, FinerLabelRasterIsSampledAtItsCellCentres) {
  // Predicted 2 cells of 1 m; labels 4 cells of 0.5 m over the first 2 m plus 2 outside.
  const auto m = compute_grid_label_metrics(predicted({100, 0}), labels({3, 3, 1, 3, 1, 1}, 0.5));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->evaluated, 4u);
  EXPECT_EQ(m->outside_prediction, 2u);
  EXPECT_EQ(m->confusion.tp, 2u);
  EXPECT_EQ(m->confusion.fn, 1u);
  EXPECT_EQ(m->confusion.tn, 1u);
}

TEST(GridLabels, Errors) {
  LabelRaster bad = labels({1, 2});
  bad.codes.pop_back();
  EXPECT_FALSE(compute_grid_label_metrics(predicted({0, 0}), bad).ok());
  EXPECT_FALSE(compute_grid_label_metrics(predicted({0, 0}), labels({0, 0})).ok());
}

TEST(GridLabels, MasksFromLabelsAndGrids) {
  const BinaryMask a = non_drivable_mask(labels({1, 2, 3, 0}));
  EXPECT_EQ(a.values, (std::vector<std::uint8_t>{0, 0, 1, BinaryMask::kUnknown}));
  const BinaryMask b = non_drivable_mask(predicted({-1, 64, 65}));
  EXPECT_EQ(b.values, (std::vector<std::uint8_t>{BinaryMask::kUnknown, 0, 1}));
  EXPECT_EQ(b.value_at({2.5, 0.5}), 1);
  EXPECT_EQ(b.value_at({7.5, 0.5}), BinaryMask::kUnknown);
}

}  // namespace
}  // namespace agrimap::eval
