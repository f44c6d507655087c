// Stage 4 of the phase-correlation SLAM (Lepej & Rakun 2016, Sec. 3.1, 3.3.2, Eqs. 8-9): the
// rotation from the angle x range images, then the translation from the Cartesian images of
// the current scan (rotated by that rotation when `derotate`, an addition of ours: the paper
// correlates the unrotated images), both by OpenCV's phase correlation (cv::phaseCorrelate:
// sub-pixel peak by a 5 x 5 weighted centroid, response = the peak's share of the energy) on
// spectra made once per scan (spectra.h).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

#include "config.h"
#include "model/gray_image.h"
#include "model/trajectory.h"
#include "spectra.h"

namespace agrimap::phasecorr {

// One scan ready for registration: its points (sensor frame [m]) and both images.
struct ScanImages {
  std::vector<Eigen::Vector2d> points;
  cv::Mat translation, rotation;  // CV_32F, see scan_images.h
};
std::size_t product_bytes(const ScanImages& images);

// Content shift of `current` against `reference` [px]: current(x) ~ reference(x - shift).
struct Correlation {
  cv::Point2d shift;
  double response = 0.0;  // in [0, 1]
};

// Phase correlation with the current image's border of `crop` px zeroed; the peak is searched
// within `max_shift` px (per axis) of `predicted` (a negative max_shift: everywhere).
Correlation correlate(const cv::Mat& reference, const cv::Mat& current, int crop, bool hanning,
                      cv::Point2d predicted = {}, double max_shift = -1);
// The same of two spectra (spectrum_of(), the current one cropped) of `size` images.
Correlation correlate_spectra(const cv::Mat& reference, const cv::Mat& current, cv::Size size,
                              cv::Point2d predicted = {}, double max_shift = -1);

struct Registration {
  Pose2 relative;  // T_reference_current of the sensor [m, rad]
  Correlation rotation, translation;
  bool accepted = false;  // both responses reached min_response
};

// The peaks are searched around `predicted`, the expected T_reference_current. The spectra are
// the reference's (with_reference()) and the current scan's (current_spectra()) under the same
// options; the current scan's images are transformed again only where a pass or `derotate`
// redraws them.
Registration register_scan(const ScanSpectra& reference, const ScanImages& current,
                           const ScanSpectra& current_spectra, const ImageOptions& images,
                           const CorrelationOptions& options, const Pose2& predicted = {});
// The same, transforming both scans' images.
Registration register_scan(const ScanImages& reference, const ScanImages& current,
                           const ImageOptions& images, const CorrelationOptions& options,
                           const Pose2& predicted = {});

// The correlation surface around zero shift (`window` px a side, the peak marked) for the
// operator; the translation images are max-pooled by `reduce` first to keep it cheap.
GrayImage correlation_surface(const cv::Mat& reference, const cv::Mat& current, int window,
                              int reduce, const Correlation& found, const std::string& caption);

}  // namespace agrimap::phasecorr
