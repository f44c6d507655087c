#include "spectra.h"

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>

#include "fft.h"
#include "registration.h"

namespace agrimap::phasecorr {
namespace {

// A buffer of this thread, kept for the next call with the same slot, size and type: a 1024^2
// temporary allocated anew each time costs its page faults, about as much as its transform.
cv::Mat& scratch(int slot, cv::Size size, int type) {
  thread_local std::map<std::tuple<int, int, int, int>, cv::Mat> buffers;
  cv::Mat& m = buffers[{slot, size.width, size.height, type}];
  m.create(size, type);
  return m;
}

const cv::Mat& hanning_window(cv::Size size) {
  thread_local std::map<std::pair<int, int>, cv::Mat> windows;
  cv::Mat& w = windows[{size.width, size.height}];
  if (w.empty()) cv::createHanningWindow(w, size, CV_32F);
  return w;
}

cv::Rect inner(const cv::Mat& image, int crop) {
  return {crop, crop, image.cols - 2 * crop, image.rows - 2 * crop};
}

// No non-zero pixel within `crop` px of the edge: cropping changes nothing.
bool blank_border(const cv::Mat& image, int crop) {
  return crop <= 0 || cv::countNonZero(image) == cv::countNonZero(image(inner(image, crop)));
}

}  // namespace

cv::Mat spectrum_of(const cv::Mat& image, int crop, bool hanning) {
  if (crop <= 0 && !hanning) return forward_dft(image);
  // The cropped, windowed image in a buffer of this thread, never in `image`'s data.
  cv::Mat& in = scratch(0, image.size(), CV_32F);
  const cv::Rect kept = crop > 0 ? inner(image, crop) : cv::Rect({0, 0}, image.size());
  if (crop > 0) in.setTo(0);
  cv::Mat inside = in(kept);
  if (hanning) {
    cv::multiply(image(kept), hanning_window(image.size())(kept), inside);
  } else {
    image(kept).copyTo(inside);
  }
  return forward_dft(in);
}

std::array<cv::Mat, 2> rotation_spectra(const cv::Mat& rotation, RotationMethod method,
                                        bool hanning) {
  if (method != RotationMethod::kSides) return {spectrum_of(rotation, 0, hanning), cv::Mat()};
  std::array<cv::Mat, 2> out;
  const int half = rotation.rows / 2;
  const cv::Range sides[] = {cv::Range(0, half), cv::Range(half, rotation.rows)};
  for (int k = 0; k < 2; ++k) {
    cv::Mat side(rotation.size(), rotation.type(), cv::Scalar(0));
    rotation.rowRange(sides[k]).copyTo(side.rowRange(sides[k]));
    out[k] = spectrum_of(side, 0, hanning);
  }
  return out;
}

ScanSpectra current_spectra(const ScanImages& scan, const ImageOptions& images,
                            const CorrelationOptions& o) {
  ScanSpectra s;
  s.cropped = spectrum_of(scan.translation, o.crop, o.hanning);
  s.rotation = rotation_spectra(scan.rotation, images.rotation, o.hanning);
  return s;
}

ScanSpectra with_reference(ScanSpectra s, const ScanImages& scan, const CorrelationOptions& o) {
  if (s.translation.empty()) {
    s.translation = blank_border(scan.translation, o.crop)
                        ? s.cropped
                        : spectrum_of(scan.translation, 0, o.hanning);
  }
  return s;
}

const cv::Mat& phase_surface(const cv::Mat& reference, const cv::Mat& current, cv::Size size) {
  CV_Assert(reference.size() == current.size() && reference.type() == CV_32FC2 &&
            current.type() == CV_32FC2);
  cv::Mat& cross = scratch(1, reference.size(), CV_32FC2);
  const float* __restrict a = reference.ptr<float>();
  const float* __restrict b = current.ptr<float>();
  float* __restrict c = cross.ptr<float>();
  // reference x conj(current) / its magnitude, scaled by 1 / n for the unscaled inverse. Written
  // without branches (and compiled without errno and traps, CMakeLists.txt) to be vectorised.
  const float scale = 1.0f / static_cast<float>(size.area());
  for (std::size_t k = 0, n = 2 * cross.total(); k < n; k += 2) {
    const float re = a[k] * b[k] + a[k + 1] * b[k + 1];
    const float im = a[k + 1] * b[k] - a[k] * b[k + 1];
    const float m = std::sqrt(re * re + im * im);
    const float normalised = scale / m;
    const float f = m > 1e-12f ? normalised : scale;
    c[k] = re * f;
    c[k + 1] = im * f;
  }
  cv::Mat& surface = scratch(2, size, CV_32F);
  inverse_dft(cross, surface);
  return surface;
}

}  // namespace agrimap::phasecorr
