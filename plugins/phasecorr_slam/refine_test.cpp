// The refinement against a local map: a scan put 2 deg and 5 cm off its true pose beside a
// track of 40 scans at their true poses is brought back; 'none' leaves the pose as it is.
#include "refine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scan_filter.h"
#include "test_rows.h"

namespace agrimap::phasecorr {
namespace {

constexpr double kStep = 0.033;  // [m] per scan, 0.5 m/s at 15 Hz

TrackPtr true_track(int n) {
  TrackPtr last;
  for (int k = 0; k < n; ++k) {
    auto node = std::make_shared<TrackNode>();
    node->previous = last;
    node->index = static_cast<std::size_t>(k);
    node->pose = {kStep * k, 0.0, 0.0};
    node->points = std::make_shared<const std::vector<Eigen::Vector2d>>(
        scan_points(testing::scan_of_rows(node->pose)));
    last = node;
  }
  return last;
}

TEST(Refinement, BringsAnOffsetScanBackToItsPose) {
  const TrackPtr track = true_track(40);
  const Pose2 truth{kStep * 40, 0.0, 0.0};
  const auto points = scan_points(testing::scan_of_rows(truth));
  const Pose2 off{truth.x, 0.05, 2.0 * M_PI / 180};
  RefinementOptions o;
  o.mode = Refinement::kCeres;
  o.ceres.rotation_weight = 1.0;
  o.ceres.translation_weight = 1.0;
  const Refined r = refine_pose(track, points, off, o);
  ASSERT_TRUE(r.refined);
  EXPECT_EQ(r.scans, 40);
  EXPECT_LT(std::abs(r.pose.yaw) * 180 / M_PI, 0.3);
  EXPECT_LT(std::abs(r.pose.y), 0.01);
  EXPECT_GT(r.score, 0.5);
}

TEST(Refinement, SpacingThinsTheLocalMapAndNoneChangesNothing) {
  const TrackPtr track = true_track(40);
  const auto points = scan_points(testing::scan_of_rows({kStep * 40, 0, 0}));
  RefinementOptions o;
  o.mode = Refinement::kCeres;
  o.spacing = 0.3;  // every 10th scan of 0.033 m: 0, 0.33, ... 1.287 -> 4 of 40
  EXPECT_EQ(refine_pose(track, points, {kStep * 40, 0, 0}, o).scans, 4);
  o.mode = Refinement::kNone;
  const Refined r = refine_pose(track, points, {1.0, 0.1, 0.2}, o);
  EXPECT_FALSE(r.refined);
  EXPECT_EQ(r.pose.x, 1.0);
  EXPECT_EQ(r.pose.yaw, 0.2);
  EXPECT_FALSE(refine_pose(nullptr, points, {}, RefinementOptions{Refinement::kCeres}).refined);
}

}  // namespace
}  // namespace agrimap::phasecorr
