#include "eval/ground_filter.h"

#include <gtest/gtest.h>

namespace agrimap::eval {
namespace {

TEST(GroundFilter, HandComputedPrecisionRecallAp) {
  //            TP    FP     FN     TN    TP
  const auto m = compute_ground_filter_metrics({true, true, false, false, true},
                                               {true, false, true, false, true});
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->counts.tp, 2u);
  EXPECT_EQ(m->counts.fp, 1u);
  EXPECT_EQ(m->counts.fn, 1u);
  EXPECT_EQ(m->counts.tn, 1u);
  EXPECT_NEAR(m->precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m->recall, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m->ap, 3.0 / 5.0, 1e-12);  // (TP + TN) / N, as the maize paper defines AP
  EXPECT_NEAR(m->f1, 2.0 / 3.0, 1e-12);
  EXPECT_TRUE(m->warnings.empty());
}

TEST(GroundFilter, PoolsFrames) {
  GroundFilterCounts counts;
  ASSERT_TRUE(accumulate_ground_labels({true, false}, {true, false}, &counts).ok());
  ASSERT_TRUE(accumulate_ground_labels({true, true}, {false, true}, &counts).ok());
  const GroundFilterMetrics m = ground_filter_metrics(counts);
  EXPECT_EQ(counts.total(), 4u);
  EXPECT_NEAR(m.precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.recall, 1.0, 1e-12);
  EXPECT_NEAR(m.ap, 0.75, 1e-12);
}

TEST(GroundFilter, UndefinedRatiosWarn) {
  const auto m = compute_ground_filter_metrics({false, false}, {false, false});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->precision, 0.0);
  EXPECT_EQ(m->ap, 1.0);
  EXPECT_EQ(m->warnings.size(), 2u);  // precision and recall
}

TEST(GroundFilter, Errors) {
  EXPECT_NE(compute_ground_filter_metrics({true}, {true, false}).error().find("1 predicted, 2"),
            std::string::npos);
  EXPECT_FALSE(compute_ground_filter_metrics({}, {}).ok());
}

TEST(GroundFilter, LabelsFromIndices) {
  EXPECT_EQ(labels_from_indices(4, {0, 2}).value(), (std::vector<bool>{true, false, true, false}));
  EXPECT_FALSE(labels_from_indices(2, {2}).ok());
  EXPECT_FALSE(labels_from_indices(2, {-1}).ok());
}

}  // namespace
}  // namespace agrimap::eval
