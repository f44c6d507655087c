#include "registration.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "scan_images.h"

namespace agrimap::phasecorr {
namespace {

const cv::Mat& hanning_window(cv::Size size) {
  thread_local cv::Mat window;
  if (window.size() != size) cv::createHanningWindow(window, size, CV_32F);
  return window;
}

cv::Mat cropped(const cv::Mat& image, int crop) {
  if (crop <= 0) return image;
  cv::Mat out = cv::Mat::zeros(image.size(), image.type());
  const cv::Rect inner(crop, crop, image.cols - 2 * crop, image.rows - 2 * crop);
  image(inner).copyTo(out(inner));
  return out;
}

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

// The normalised cross-power spectrum's inverse: real, peak at -shift (periodic).
cv::Mat phase_surface(const cv::Mat& reference, const cv::Mat& current, bool hanning) {
  cv::Mat a = reference, b = current;
  if (hanning) {
    // Into new matrices: `a = reference.mul(w)` would write into the caller's images (a
    // cv::MatExpr is assigned into the matrix's data), windowing them again at every use.
    const cv::Mat& w = hanning_window(reference.size());
    a = cv::Mat();
    b = cv::Mat();
    cv::multiply(reference, w, a);
    cv::multiply(current, w, b);
  }
  cv::Mat fa, fb, cross;
  cv::dft(a, fa, cv::DFT_COMPLEX_OUTPUT);
  cv::dft(b, fb, cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(fa, fb, cross, 0, true);
  auto* c = cross.ptr<cv::Vec2f>();
  for (std::size_t k = 0, n = cross.total(); k < n; ++k) {
    const float m = std::hypot(c[k][0], c[k][1]);
    if (m > 1e-12f) c[k] /= m;
  }
  cv::Mat surface;
  cv::idft(cross, surface, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
  return surface;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }
// A periodic index as the signed shift it stands for, in [-n/2, n/2).
double signed_shift(double i, int n) { return i >= n / 2.0 ? i - n : i; }

}  // namespace

Correlation correlate(const cv::Mat& reference, const cv::Mat& current, int crop, bool hanning,
                      cv::Point2d predicted, double max_shift) {
  Correlation c;
  const cv::Mat s = phase_surface(reference, cropped(current, crop), hanning);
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
Correlation correlate_sides(const cv::Mat& reference, const cv::Mat& current,
                            const CorrelationOptions& o, double predicted_yaw, double row_angle) {
  const int half = reference.rows / 2;
  Correlation sum;
  double weight = 0.0, shift = 0.0;
  for (const cv::Range rows : {cv::Range(0, half), cv::Range(half, reference.rows)}) {
    cv::Mat a = cv::Mat::zeros(reference.size(), reference.type());
    cv::Mat b = cv::Mat::zeros(current.size(), current.type());
    reference.rowRange(rows).copyTo(a.rowRange(rows));
    current.rowRange(rows).copyTo(b.rowRange(rows));
    const Correlation c = correlate(a, b, 0, o.hanning, {0.0, -predicted_yaw / row_angle},
                                    o.max_rotation / row_angle);
    weight += c.response;
    shift += c.response * c.shift.y;
    sum.response = std::max(sum.response, c.response);
  }
  sum.shift = {0.0, weight > 0 ? shift / weight : 0.0};
  return sum;
}

}  // namespace

Registration register_scan(const ScanImages& reference, const ScanImages& current,
                           const ImageOptions& images, const CorrelationOptions& o,
                           const Pose2& predicted) {
  Registration r;
  const double row_angle = rotation_row_angle(images);
  const cv::Point2d expected(-predicted.x / images.cell_size, predicted.y / images.cell_size);
  Pose2 found = predicted;
  for (int pass = 0; pass < std::max(1, o.passes); ++pass) {
    // Pass 2 on: the current scan moved back by the translation found, so that its rotation
    // image differs from the reference's by the rotation alone.
    const cv::Mat rot = pass == 0
                            ? current.rotation
                            : rotation_image(moved(current.points, {found.x, found.y, 0}), images);
    r.rotation = images.rotation == RotationMethod::kSides
                     ? correlate_sides(reference.rotation, rot, o, predicted.yaw, row_angle)
                     : correlate(reference.rotation, rot, 0, o.hanning,
                                 {0.0, -predicted.yaw / row_angle}, o.max_rotation / row_angle);
    // A sensor turned by +yaw sees the world at angles smaller by yaw: rows move up.
    found.yaw = -r.rotation.shift.y * row_angle;
    const cv::Mat trans = o.derotate && std::abs(found.yaw) > 1e-6
                              ? translation_image(moved(current.points, {0, 0, found.yaw}), images)
                              : current.translation;
    // p_reference = R p_current + t: the (rotated) content moves by -t; +y is up the image.
    r.translation = correlate(reference.translation, trans, o.crop, o.hanning, expected,
                              o.max_shift / images.cell_size);
    found.x = -r.translation.shift.x * images.cell_size;
    found.y = r.translation.shift.y * images.cell_size;
  }
  r.relative = found;
  r.accepted = r.rotation.response >= o.min_response && r.translation.response >= o.min_response;
  return r;
}

GrayImage correlation_surface(const cv::Mat& reference, const cv::Mat& current, int window,
                              int reduce, const Correlation& found, const std::string& caption) {
  const cv::Mat a = max_pooled(reference, reduce), b = max_pooled(current, reduce);
  cv::Mat fa, fb, cross;
  cv::dft(a, fa, cv::DFT_COMPLEX_OUTPUT);
  cv::dft(b, fb, cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(fb, fa, cross, 0, true);
  std::vector<cv::Mat> parts;
  cv::split(cross, parts);
  cv::Mat magnitude;
  cv::magnitude(parts[0], parts[1], magnitude);
  magnitude += 1e-9f;
  parts[0] /= magnitude;
  parts[1] /= magnitude;
  cv::merge(parts, cross);
  cv::Mat surface;
  cv::idft(cross, surface, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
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
