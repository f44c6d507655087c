#include "registration.h"

#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "scan_images.h"

namespace agrimap::phasecorr {
namespace {

cv::Mat max_pooled(const cv::Mat& image, int reduce) {
  if (reduce <= 1) return image;
  cv::Mat out;
  cv::resize(image, out, cv::Size(image.cols / reduce, image.rows / reduce), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

std::size_t product_bytes(const ScanImages& s) {
  return sizeof(s) + s.points.size() * sizeof(Eigen::Vector2d) +
         s.translation.total() * s.translation.elemSize() +
         s.rotation.total() * s.rotation.elemSize();
}

namespace {

int wrap(int i, int n) { return ((i % n) + n) % n; }
// A periodic index as the signed shift it stands for, in [-n/2, n/2).
double signed_shift(double i, int n) { return i >= n / 2.0 ? i - n : i; }

}  // namespace

Correlation correlate(const cv::Mat& reference, const cv::Mat& current, int crop, bool hanning,
                      cv::Point2d predicted, double max_shift) {
  return correlate_spectra(spectrum_of(reference, 0, hanning), spectrum_of(current, crop, hanning),
                           reference.size(), predicted, max_shift);
}

Correlation correlate_spectra(const cv::Mat& reference, const cv::Mat& current, cv::Size size,
                              cv::Point2d predicted, double max_shift) {
  Correlation c;
  const cv::Mat s = phase_surface(reference, current, size);
  const int w = s.cols, h = s.rows;
  // The peak of a shift d lies at index -d: search there around the prediction.
  const int rx = max_shift < 0 ? w / 2 : std::min(w / 2, static_cast<int>(std::ceil(max_shift)));
  const int ry = max_shift < 0 ? h / 2 : std::min(h / 2, static_cast<int>(std::ceil(max_shift)));
  const int px = static_cast<int>(std::lround(-predicted.x)),
            py = static_cast<int>(std::lround(-predicted.y));
  // ry == h / 2 covers [-h/2, h/2): every index once.
  const int ry_end = 2 * ry + 1 > h ? h - ry - 1 : ry, rx_end = 2 * rx + 1 > w ? w - rx - 1 : rx;
  int bx = 0, by = 0;
  float best = -std::numeric_limits<float>::infinity();
  for (int dy = -ry; dy <= ry_end; ++dy) {
    for (int dx = -rx; dx <= rx_end; ++dx) {
      const float v = s.at<float>(wrap(py + dy, h), wrap(px + dx, w));
      if (v > best) best = v, bx = px + dx, by = py + dy;
    }
  }
  // 5 x 5 weighted centroid (as cv::phaseCorrelate), periodic.
  double sum = 0, sx = 0, sy = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const double v = s.at<float>(wrap(by + dy, h), wrap(bx + dx, w));
      sum += v, sx += v * (bx + dx), sy += v * (by + dy);
    }
  }
  if (!(sum > 0) || !std::isfinite(sum)) return c;  // blank images: no peak, response 0
  c.shift = {-signed_shift(std::fmod(sx / sum + 10.0 * w, w), w),
             -signed_shift(std::fmod(sy / sum + 10.0 * h, h), h)};
  c.response = sum;
  return c;
}

namespace {

std::vector<Eigen::Vector2d> moved(const std::vector<Eigen::Vector2d>& points, const Pose2& by) {
  const double c = std::cos(by.yaw), s = std::sin(by.yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    out.emplace_back(by.x + c * p.x() - s * p.y(), by.y + s * p.x() + c * p.y());
  }
  return out;
}

// The rotation from each half of the angle x range images (beams left and right of straight
// ahead) on its own, averaged by response: driving forward turns the readings on the left
// one way and those on the right the other, which one correlation of the whole image
// mistakes for a rotation (the peak of the stronger side wins).
Correlation correlate_sides(const std::array<cv::Mat, 2>& reference,
                            const std::array<cv::Mat, 2>& current, cv::Size size,
                            const CorrelationOptions& o, double predicted_yaw, double row_angle) {
  Correlation sum;
  double weight = 0.0, shift = 0.0;
  for (int side = 0; side < 2; ++side) {
    const Correlation c =
        correlate_spectra(reference[side], current[side], size, {0.0, -predicted_yaw / row_angle},
                          o.max_rotation / row_angle);
    weight += c.response;
    shift += c.response * c.shift.y;
    sum.response = std::max(sum.response, c.response);
  }
  sum.shift = {0.0, weight > 0 ? shift / weight : 0.0};
  return sum;
}

}  // namespace

Registration register_scan(const ScanSpectra& reference, const ScanImages& current,
                           const ScanSpectra& current_spectra, const ImageOptions& images,
                           const CorrelationOptions& o, const Pose2& predicted) {
  Registration r;
  const double row_angle = rotation_row_angle(images);
  const cv::Point2d expected(-predicted.x / images.cell_size, predicted.y / images.cell_size);
  const bool sides = images.rotation == RotationMethod::kSides;
  Pose2 found = predicted;
  for (int pass = 0; pass < std::max(1, o.passes); ++pass) {
    // Pass 2 on: the current scan moved back by the translation found, so that its rotation
    // image differs from the reference's by the rotation alone.
    const std::array<cv::Mat, 2> rot =
        pass == 0
            ? current_spectra.rotation
            : rotation_spectra(rotation_image(moved(current.points, {found.x, found.y, 0}), images),
                               images.rotation, o.hanning);
    r.rotation =
        sides ? correlate_sides(reference.rotation, rot, current.rotation.size(), o, predicted.yaw,
                                row_angle)
              : correlate_spectra(reference.rotation[0], rot[0], current.rotation.size(),
                                  {0.0, -predicted.yaw / row_angle}, o.max_rotation / row_angle);
    // A sensor turned by +yaw sees the world at angles smaller by yaw: rows move up.
    found.yaw = -r.rotation.shift.y * row_angle;
    const cv::Mat trans =
        o.derotate && std::abs(found.yaw) > 1e-6
            ? spectrum_of(translation_image(moved(current.points, {0, 0, found.yaw}), images),
                          o.crop, o.hanning)
            : current_spectra.cropped;
    // p_reference = R p_current + t: the (rotated) content moves by -t; +y is up the image.
    r.translation = correlate_spectra(reference.translation, trans, current.translation.size(),
                                      expected, o.max_shift / images.cell_size);
    found.x = -r.translation.shift.x * images.cell_size;
    found.y = r.translation.shift.y * images.cell_size;
  }
  r.relative = found;
  r.accepted = r.rotation.response >= o.min_response && r.translation.response >= o.min_response;
  return r;
}

Registration register_scan(const ScanImages& reference, const ScanImages& current,
                           const ImageOptions& images, const CorrelationOptions& options,
                           const Pose2& predicted) {
  ScanSpectra ref;
  ref.translation = spectrum_of(reference.translation, 0, options.hanning);
  ref.rotation = rotation_spectra(reference.rotation, images.rotation, options.hanning);
  return register_scan(ref, current, current_spectra(current, images, options), images, options,
                       predicted);
}

GrayImage correlation_surface(const cv::Mat& reference, const cv::Mat& current, int window,
                              int reduce, const Correlation& found, const std::string& caption) {
  const cv::Mat a = max_pooled(reference, reduce), b = max_pooled(current, reduce);
  // Peak at +shift: the current image's spectrum in the reference's place.
  const cv::Mat surface =
      phase_surface(spectrum_of(b, 0, false), spectrum_of(a, 0, false), a.size());
  // Zero shift at the centre of a window x window crop (periodic indices).
  const int w = std::min({window, a.cols, a.rows});
  GrayImage g;
  g.width = g.height = w;
  g.caption = caption;
  g.pixels.resize(static_cast<std::size_t>(w) * w);
  for (int r = 0; r < w; ++r) {
    for (int c = 0; c < w; ++c) {
      const int sr = ((r - w / 2) % a.rows + a.rows) % a.rows;
      const int sc = ((c - w / 2) % a.cols + a.cols) % a.cols;
      g.pixels[static_cast<std::size_t>(r) * w + c] = surface.at<float>(sr, sc);
    }
  }
  g.marks.push_back({w / 2 + found.shift.x / reduce, w / 2 + found.shift.y / reduce,
                     "response " + std::to_string(found.response).substr(0, 5)});
  return g;
}

}  // namespace agrimap::phasecorr
