#include "scan_images.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace agrimap::phasecorr {
namespace {

void dilate_in_place(cv::Mat& image, int radius) {
  if (radius <= 0) return;
  const int side = 2 * radius + 1;
  cv::dilate(image, image, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(side, side)));
}

}  // namespace

cv::Mat translation_image(const std::vector<Eigen::Vector2d>& points, const ImageOptions& o) {
  const int n = o.translation_size;
  cv::Mat image = cv::Mat::zeros(n, n, CV_32F);
  const double half = 0.5 * n;
  for (const auto& p : points) {
    const int col = static_cast<int>(std::floor(half + p.x() / o.cell_size));
    const int row = static_cast<int>(std::floor(half - p.y() / o.cell_size));
    if (col >= 0 && row >= 0 && col < n && row < n) image.at<float>(row, col) = 1.0f;
  }
  dilate_in_place(image, o.dilation);
  return image;
}

double rotation_row_angle(const ImageOptions& o) { return kRotationSpan / o.rotation_size; }

cv::Mat rotation_image(const std::vector<Eigen::Vector2d>& points, const ImageOptions& o) {
  const int n = o.rotation_size;
  cv::Mat image = cv::Mat::zeros(n, n, CV_32F);
  const double row_angle = rotation_row_angle(o);
  for (const auto& p : points) {
    const double a = std::atan2(p.y(), p.x());
    // Nearest row: a 1 deg scanner's beams lie on whole rows, where floor() would split them
    // between two rows by rounding noise and bias a sub-row shift by half a row.
    const int row = static_cast<int>(std::lround((a + 0.5 * kRotationSpan) / row_angle));
    const int col = static_cast<int>(std::floor(p.norm() / o.range_max * n));
    if (col >= 0 && row >= 0 && col < n && row < n) image.at<float>(row, col) = 1.0f;
  }
  dilate_in_place(image, o.dilation);
  return image;
}

GrayImage to_gray_image(const cv::Mat& image, const std::string& caption, int max_side) {
  const int factor = std::max(1, (std::max(image.cols, image.rows) + max_side - 1) / max_side);
  GrayImage g;
  g.width = image.cols / factor;
  g.height = image.rows / factor;
  g.caption = caption;
  g.pixels.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0.0f);
  for (int r = 0; r < g.height * factor; ++r) {
    const float* row = image.ptr<float>(r);
    float* out = g.pixels.data() + static_cast<std::size_t>(r / factor) * g.width;
    for (int c = 0; c < g.width; ++c, row += factor) {
      for (int k = 0; k < factor; ++k) out[c] = std::max(out[c], row[k]);
    }
  }
  return g;
}

}  // namespace agrimap::phasecorr
