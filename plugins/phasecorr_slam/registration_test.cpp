// Phase correlation of synthetic scan pairs: a known shift and rotation is recovered to within
// one cell and one degree; blank images are rejected by their response.
#include "registration.h"

#include <gtest/gtest.h>

#include "scan_filter.h"
#include "scan_images.h"
#include "test_rows.h"

#include <opencv2/imgproc.hpp>

namespace agrimap::phasecorr {
namespace {

// Our additions on (the defaults are the paper's registration: see README.md, "Status"), at
// 512 px of 0.02 m; kCell is one cell.
RegistrationOptions ours() {
  RegistrationOptions o;
  o.images.translation_size = 512;
  o.images.cell_size = 0.02;
  o.images.rotation = RotationMethod::kSides;
  o.correlation.crop = 50;
  o.correlation.hanning = false;
  o.correlation.derotate = true;
  o.correlation.passes = 2;
  return o;
}
const double kCell = ours().images.cell_size;

ScanImages images_of(const LaserScan& scan, const ImageOptions& o) {
  ScanImages s;
  s.points = scan_points(scan);
  s.translation = translation_image(s.points, o);
  s.rotation = rotation_image(s.points, o);
  return s;
}

Registration register_pair(const Pose2& a, const Pose2& b, const RegistrationOptions& o = ours()) {
  testing::Rows rows;
  rows.spacing = 0.7;  // irregular against the shifts tried
  const LaserScan sa = filter_range(testing::scan_of_rows(a, rows), {}).scan;
  const LaserScan sb = filter_range(testing::scan_of_rows(b, rows), {}).scan;
  return register_scan(images_of(sa, o.images), images_of(sb, o.images), o.images, o.correlation);
}

TEST(Registration, RecoversAForwardShiftToWithinOneCell) {
  const Registration r = register_pair({0, 0, 0}, {0.05, 0.0, 0.0});
  EXPECT_TRUE(r.accepted);
  EXPECT_NEAR(r.relative.x, 0.05, kCell);
  EXPECT_NEAR(r.relative.y, 0.0, kCell);
  EXPECT_NEAR(r.relative.yaw, 0.0, M_PI / 180);
}

TEST(Registration, RecoversASidewaysShiftAndARotation) {
  const double yaw = 2.0 * M_PI / 180;
  const Registration r = register_pair({0, 0, 0}, {0.03, 0.04, yaw});
  EXPECT_TRUE(r.accepted);
  EXPECT_NEAR(r.relative.yaw, yaw, M_PI / 180);
  EXPECT_NEAR(r.relative.x, 0.03, kCell);
  EXPECT_NEAR(r.relative.y, 0.04, kCell);
}

TEST(Registration, AgreesWithTheTruthInTheReferenceFrame) {
  // The second pose seen from the first, which is itself turned: T_a_b, not b - a.
  const Pose2 a{1.0, 0.2, 0.1}, b{1.06, 0.22, 0.13};
  const Registration r = register_pair(a, b);
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  EXPECT_NEAR(r.relative.x, c * (b.x - a.x) + s * (b.y - a.y), kCell);
  EXPECT_NEAR(r.relative.y, -s * (b.x - a.x) + c * (b.y - a.y), kCell);
  EXPECT_NEAR(r.relative.yaw, b.yaw - a.yaw, M_PI / 180);
}

TEST(Registration, BlankImagesAreRejectedNotIntegrated) {
  ImageOptions o;
  ScanImages blank;
  blank.translation = translation_image({}, o);
  blank.rotation = rotation_image({}, o);
  const Registration r = register_scan(blank, blank, o, {});
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.translation.response, 0.0);
}

TEST(Registration, SurfaceMarksThePeakItShows) {
  RegistrationOptions o;
  const LaserScan sa = testing::scan_of_rows({0, 0, 0});
  const LaserScan sb = testing::scan_of_rows({0, 0, 0.05});
  const ScanImages a = images_of(sa, o.images), b = images_of(sb, o.images);
  const Correlation c = correlate(a.rotation, b.rotation, 0, false);
  const GrayImage g = correlation_surface(a.rotation, b.rotation, 64, 1, c, "rotation");
  ASSERT_EQ(g.width, 64);
  ASSERT_EQ(g.marks.size(), 1u);
  int best = 0;
  for (int k = 1; k < 64 * 64; ++k) best = g.pixels[k] > g.pixels[best] ? k : best;
  EXPECT_NEAR(g.marks[0].col, best % 64, 1.5);
  EXPECT_NEAR(g.marks[0].row, best / 64, 1.5);
}

}  // namespace
}  // namespace agrimap::phasecorr

namespace agrimap::phasecorr {
namespace {

TEST(Registration, UnboundedSearchFindsWhatCvPhaseCorrelateFinds) {
  ImageOptions o;
  const LaserScan sa = testing::scan_of_rows({0, 0, 0});
  const LaserScan sb = testing::scan_of_rows({0.043, -0.021, 0});
  const cv::Mat a = translation_image(scan_points(sa), o),
                b = translation_image(scan_points(sb), o);
  double response = 0;
  cv::Mat window;
  cv::createHanningWindow(window, a.size(), CV_32F);
  const cv::Point2d theirs = cv::phaseCorrelate(a, b, window, &response);
  const Correlation ours = correlate(a, b, 0, true);
  EXPECT_NEAR(ours.shift.x, theirs.x, 0.1);  // px; the same peak, centroids differ slightly
  EXPECT_NEAR(ours.shift.y, theirs.y, 0.1);
  EXPECT_NEAR(ours.response, response, 0.02);
}

TEST(Registration, BoundedSearchIsNotFooledByTheRowPeriod) {
  // Trunks every 0.5 m: a 0.05 m step also matches -0.45 m; the bounded search finds 0.05.
  testing::Rows rows;
  ImageOptions o;
  const LaserScan sa = filter_range(testing::scan_of_rows({0, 0, 0}, rows), {}).scan;
  const LaserScan sb = filter_range(testing::scan_of_rows({0.05, 0, 0}, rows), {}).scan;
  ScanImages a = images_of(sa, o), b = images_of(sb, o);
  const Registration r = register_scan(a, b, o, {});
  EXPECT_NEAR(r.relative.x, 0.05, kCell);
}

}  // namespace
}  // namespace agrimap::phasecorr

namespace agrimap::phasecorr {
namespace {

TEST(Registration, LeavesTheScansImagesAsTheyWere) {
  // The images are products of the `images` step, shared with the views and later frames:
  // windowing or cropping them in place would change every later use of the scan.
  RegistrationOptions o;
  const LaserScan sa = testing::scan_of_rows({0, 0, 0});
  const LaserScan sb = testing::scan_of_rows({0.033, 0, 0.01});
  const ScanImages a = images_of(sa, o.images), b = images_of(sb, o.images);
  const ScanImages a0{a.points, a.translation.clone(), a.rotation.clone()};
  const ScanImages b0{b.points, b.translation.clone(), b.rotation.clone()};
  ASSERT_TRUE(o.correlation.hanning);
  const Registration first = register_scan(a, b, o.images, o.correlation);
  for (const auto& [now, then] : {std::pair{&a, &a0}, std::pair{&b, &b0}}) {
    EXPECT_EQ(cv::norm(now->translation, then->translation, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(now->rotation, then->rotation, cv::NORM_INF), 0.0);
  }
  const Registration again = register_scan(a, b, o.images, o.correlation);
  EXPECT_EQ(again.relative.x, first.relative.x);
  EXPECT_EQ(again.relative.yaw, first.relative.yaw);
  EXPECT_EQ(again.rotation.response, first.rotation.response);
}

}  // namespace
}  // namespace agrimap::phasecorr

namespace agrimap::phasecorr {
namespace {

TEST(ScanImages, GrayImageIsTheBlockMaximum) {
  cv::Mat image(300, 260, CV_32F);
  cv::randu(image, -1.0f, 1.0f);
  const GrayImage g = to_gray_image(image, "noise", 128);  // 3 x 3 blocks, 100 x 86
  ASSERT_EQ(g.width, 86);
  ASSERT_EQ(g.height, 100);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      double block = 0.0;  // at least 0, as the image's background
      cv::minMaxLoc(image(cv::Rect(3 * c, 3 * r, 3, 3)), nullptr, &block);
      ASSERT_EQ(g.pixels[static_cast<std::size_t>(r) * g.width + c], std::max(0.0f, float(block)))
          << r << ", " << c;
    }
  }
}

}  // namespace
}  // namespace agrimap::phasecorr
