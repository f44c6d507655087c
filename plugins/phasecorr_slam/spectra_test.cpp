// The FFTW spectra against OpenCV's cv::dft (what the registration used before), and the
// uncropped spectrum shared with the cropped one only when cropping changes nothing.
#include "spectra.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "registration.h"
#include "scan_filter.h"
#include "scan_images.h"
#include "test_rows.h"

namespace agrimap::phasecorr {
namespace {

// The normalised cross-power spectrum's inverse by cv::dft (full complex spectra).
cv::Mat opencv_surface(const cv::Mat& reference, const cv::Mat& current, int crop) {
  cv::Mat window, a, b, fa, fb, cross, surface;
  cv::createHanningWindow(window, reference.size(), CV_32F);
  cv::Mat cropped(current.size(), CV_32F, cv::Scalar(0));
  const cv::Rect inner(crop, crop, current.cols - 2 * crop, current.rows - 2 * crop);
  current(inner).copyTo(cropped(inner));
  cv::multiply(reference, window, a);
  cv::multiply(cropped, window, b);
  cv::dft(a, fa, cv::DFT_COMPLEX_OUTPUT);
  cv::dft(b, fb, cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(fa, fb, cross, 0, true);
  for (auto it = cross.begin<cv::Vec2f>(); it != cross.end<cv::Vec2f>(); ++it) {
    const float m = std::hypot((*it)[0], (*it)[1]);
    if (m > 1e-12f) *it /= m;
  }
  cv::idft(cross, surface, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
  return surface;
}

ScanImages scan_at(const Pose2& pose, const ImageOptions& o, double range_max = 4.0) {
  ScanImages s;
  s.points = scan_points(testing::scan_of_rows(pose, {}, 0.0, 270.0, 1.0, range_max));
  s.translation = translation_image(s.points, o);
  s.rotation = rotation_image(s.points, o);
  return s;
}

TEST(Spectra, PhaseSurfaceAgreesWithOpenCvsDft) {
  ImageOptions o;
  o.translation_size = 256;
  o.cell_size = 0.04;
  const ScanImages a = scan_at({0, 0, 0}, o, 6.0), b = scan_at({0.05, 0.02, 0.03}, o, 6.0);
  for (const int crop : {0, 25}) {
    const cv::Mat theirs = opencv_surface(a.translation, b.translation, crop);
    const cv::Mat ours =
        phase_surface(spectrum_of(a.translation, 0, true), spectrum_of(b.translation, crop, true),
                      a.translation.size());
    double peak = 0;
    cv::minMaxLoc(theirs, nullptr, &peak);
    EXPECT_GT(peak, 0.05);
    EXPECT_LT(cv::norm(ours, theirs, cv::NORM_INF), 1e-5) << "crop " << crop;
  }
}

TEST(Spectra, TheReferenceSpectrumIsTheCroppedOneOnlyWhenTheBorderIsBlank) {
  CorrelationOptions c;
  ImageOptions o;
  o.translation_size = 256;
  o.cell_size = 0.04;  // 5.12 m a side; a crop of 25 px leaves 4.12 m
  c.crop = 25;
  for (const double range_max : {4.0, 6.0}) {
    const ScanImages s = scan_at({0, 0, 0}, o, range_max);
    const ScanSpectra sp = with_reference(current_spectra(s, o, c), s, c);
    const cv::Mat uncropped = spectrum_of(s.translation, 0, c.hanning);
    EXPECT_EQ(sp.translation.data == sp.cropped.data, range_max == 4.0);
    EXPECT_LT(cv::norm(sp.translation, uncropped, cv::NORM_INF), 1e-3 * cv::norm(uncropped));
    if (range_max > 4.0) {
      EXPECT_GT(cv::norm(sp.cropped, uncropped, cv::NORM_INF), 1.0);
    }
  }
}

TEST(Spectra, KeptSpectraRegisterAsTheImagesDo) {
  RegistrationOptions o;
  o.images.translation_size = 512;
  o.images.cell_size = 0.02;
  o.correlation.crop = 50;
  const ScanImages a = scan_at({0, 0, 0}, o.images), b = scan_at({0.04, -0.01, 0.02}, o.images);
  const Registration direct = register_scan(a, b, o.images, o.correlation);
  const ScanSpectra ref =
      with_reference(current_spectra(a, o.images, o.correlation), a, o.correlation);
  const Registration kept =
      register_scan(ref, b, current_spectra(b, o.images, o.correlation), o.images, o.correlation);
  EXPECT_EQ(kept.relative.x, direct.relative.x);
  EXPECT_EQ(kept.relative.y, direct.relative.y);
  EXPECT_EQ(kept.relative.yaw, direct.relative.yaw);
  EXPECT_NEAR(kept.relative.x, 0.04, o.images.cell_size);
}

}  // namespace
}  // namespace agrimap::phasecorr
