#include "structure.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace agrimap::uav {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Occupancy as 0..1 floats (unknown: 0) and the known mask, row index = grid cy.
void to_mats(const OccupancyGrid& g, cv::Mat* value, cv::Mat* known) {
  *value = cv::Mat::zeros(g.height(), g.width(), CV_32F);
  *known = cv::Mat::zeros(g.height(), g.width(), CV_8U);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      const int v = g.at(cx, cy);
      if (v < 0) continue;
      value->at<float>(cy, cx) = static_cast<float>(v) / 100.0f;
      known->at<std::uint8_t>(cy, cx) = 255;
    }
  }
}

// Dominant line direction [rad, grid frame, 0..pi) of the occupied cells by Hough lines on a
// window of at most 800 px a side (`res` [m] the grid's cell); nullopt when no line has
// enough votes.
std::optional<double> hough_direction(const cv::Mat& value, double res) {
  // The middle 800 x 800 cells at full resolution: shrinking a large field's raster instead
  // blurs 0.6 m rows away and leaves the field's outline as the strongest line.
  const double f = 1.0;
  const int cw = std::min(value.cols, 800), ch = std::min(value.rows, 800);
  const cv::Mat middle = value(cv::Rect((value.cols - cw) / 2, (value.rows - ch) / 2, cw, ch));
  cv::Mat small, binary;
  middle.copyTo(small);
  cv::threshold(small, binary, 0.35, 255, cv::THRESH_BINARY);
  binary.convertTo(binary, CV_8U);
  std::vector<cv::Vec2f> lines;
  // A line needs 3 m of occupied cells; the strongest lines vote for the direction.
  const int votes = std::max(20, static_cast<int>(std::lround(3.0 * f / res)));
  cv::HoughLines(binary, lines, 1.0, kPi / 180.0, votes);
  if (lines.empty()) return std::nullopt;
  std::vector<int> hist(180, 0);  // theta of the strongest lines, 1 deg bins
  for (std::size_t i = 0; i < std::min<std::size_t>(lines.size(), 200); ++i) {
    ++hist[static_cast<int>(std::lround(lines[i][1] * 180.0 / kPi)) % 180];
  }
  // Sharpness of the column profile after turning direction `a` onto the columns: rows
  // along the columns give all-row and all-lane columns. The profile's trend over 10 m is
  // taken out first, so that the field's outline (how much field a column crosses) does not
  // count.
  const int trend = 2 * static_cast<int>(5.0 / res) + 1;
  auto sharpness = [&](double a) {
    cv::Mat rot, profile, smooth, mean, dev;
    const cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(small.cols / 2.0f, small.rows / 2.0f),
                                              (kPi / 2.0 - a) * -180.0 / kPi, 1.0);
    cv::warpAffine(small, rot, m, small.size());
    cv::reduce(rot, profile, 0, cv::REDUCE_SUM, CV_64F);
    cv::blur(profile, smooth, cv::Size(trend, 1), cv::Point(-1, -1), cv::BORDER_REPLICATE);
    cv::meanStdDev(profile - smooth, mean, dev);
    return dev.at<double>(0);
  };
  // The Hough peaks are candidates (plants in a lattice also line up diagonally); the
  // sharpest profile among the 8 strongest picks the rows.
  double dir = 0.0, best_dev = -1.0;
  for (int k = 0; k < 8; ++k) {
    const auto it = std::max_element(hist.begin(), hist.end());
    if (*it == 0) break;
    const double a = std::fmod((it - hist.begin()) * kPi / 180.0 + kPi / 2.0, kPi);
    *it = 0;
    if (const double d = sharpness(a); d > best_dev) best_dev = d, dir = a;
  }
  // Refined to 0.025 deg: +-3 deg around it (thick rows give lines a few degrees off), then
  // +-0.25 deg (a 1 deg error shifts a 50 m row by 0.9 m, more than a berry lane's half width).
  for (const auto& [span, step] : {std::pair{3.0, 0.25}, std::pair{0.25, 0.025}}) {
    const double centre = dir;
    for (double d = -span; d <= span + 1e-9; d += step) {
      const double a = centre + d * kPi / 180.0;
      if (const double v = sharpness(a); v > best_dev) best_dev = v, dir = a;
    }
  }
  return std::fmod(dir + kPi, kPi);
}

// The summed, per-kernel normalised rectangular waves across the rows (formula 3, centred):
// stripes of the crop width at multiples of crop + lane width, three periods wide [px].
cv::Mat summed_kernel(const std::vector<std::pair<double, double>>& widths, double res) {
  int half = 0;
  for (const auto& [c, r] : widths)
    half = std::max(half, static_cast<int>(std::ceil((1.5 * (c + r) + c / 2) / res)));
  cv::Mat k = cv::Mat::zeros(1, 2 * half + 1, CV_32F);
  for (const auto& [c, r] : widths) {
    cv::Mat one = cv::Mat::zeros(1, 2 * half + 1, CV_32F);
    for (int i = -half; i <= half; ++i) {
      const double x = i * res;
      for (int s = -1; s <= 1; ++s) {
        if (std::abs(x - s * (c + r)) <= c / 2) one.at<float>(0, i + half) = 1.0f;
      }
    }
    k += one / cv::sum(one)[0];
  }
  return k;
}

// Column runs of the rotated structure map whose occupied share exceeds one half.
std::vector<RowBand> find_rows(const cv::Mat& binary, const cv::Mat& known, double res,
                               double min_width, const Eigen::Vector2d& corner) {
  std::vector<RowBand> rows;
  std::vector<double> share(binary.cols, 0.0);
  int y_lo = binary.rows, y_hi = -1;
  for (int y = 0; y < known.rows; ++y) {
    if (cv::countNonZero(binary.row(y)) > 0) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  if (y_hi < 0) return rows;
  for (int x = 0; x < binary.cols; ++x) {
    share[x] = cv::countNonZero(binary.col(x).rowRange(y_lo, y_hi + 1)) / double(y_hi - y_lo + 1);
  }
  for (int x = 0; x < binary.cols;) {
    if (share[x] <= 0.5) {
      ++x;
      continue;
    }
    int e = x;
    while (e < binary.cols && share[e] > 0.5) ++e;
    if ((e - x) * res >= min_width) {
      const cv::Mat band = binary.colRange(x, e);
      int lo = band.rows, hi = -1;
      for (int y = 0; y < band.rows; ++y) {
        if (cv::countNonZero(band.row(y)) * 2 > band.cols)
          lo = std::min(lo, y), hi = std::max(hi, y);
      }
      // Pixel u's centre is at corner + u res, so a run [x, e) spans x - 0.5 .. e - 0.5.
      rows.push_back({corner.x() + (x - 0.5) * res, corner.x() + (e - 0.5) * res,
                      corner.y() + (lo - 0.5) * res, corner.y() + (hi + 0.5) * res});
    }
    x = e;
  }
  return rows;
}

// Otsu's level (0..255) over the pixels of `im` above `floor`: the headland and the field's
// surroundings, where the correlation is 0, would otherwise pull the level down and widen
// the rows.
int otsu_level(const cv::Mat& im, int floor) {
  std::vector<double> hist(256, 0.0);
  for (int y = 0; y < im.rows; ++y) {
    for (int x = 0; x < im.cols; ++x) {
      const int v = im.at<std::uint8_t>(y, x);
      if (v > floor) hist[v] += 1;
    }
  }
  double total = 0, sum = 0;
  for (int v = 0; v < 256; ++v) total += hist[v], sum += v * hist[v];
  double w0 = 0, s0 = 0, best = -1;
  int level = 128;
  for (int t = 0; t < 256; ++t) {
    w0 += hist[t], s0 += t * hist[t];
    if (w0 == 0 || w0 == total) continue;
    const double m0 = s0 / w0, m1 = (sum - s0) / (total - w0);
    const double between = w0 * (total - w0) * (m0 - m1) * (m0 - m1);
    if (between > best) best = between, level = t;
  }
  return level;
}

std::string check(const StructureOptions& o) {
  if (!(o.crop_width_min > 0) || o.crop_width_max < o.crop_width_min) return "crop widths";
  if (!(o.lane_width_min > 0) || o.lane_width_max < o.lane_width_min) return "lane widths";
  if (!(o.kernel_step > 0)) return "kernel_step";
  return {};
}

}  // namespace

Eigen::Vector2d StructureResult::to_rotated(const Eigen::Vector2d& p) const {
  return Eigen::Rotation2Dd(rotation) * (p - pivot);
}
Eigen::Vector2d StructureResult::to_map(const Eigen::Vector2d& p) const {
  return Eigen::Rotation2Dd(-rotation) * p + pivot;
}

std::vector<std::pair<double, double>> kernel_widths(const StructureOptions& o) {
  std::vector<double> crops, lanes;
  for (double c = o.crop_width_min; c <= o.crop_width_max + 1e-9; c += o.kernel_step)
    crops.push_back(c);
  for (double r = o.lane_width_min; r <= o.lane_width_max + 1e-9; r += o.kernel_step)
    lanes.push_back(r);
  std::vector<std::pair<double, double>> out;
  if (o.combination == KernelCombination::kPaired) {
    for (std::size_t i = 0; i < std::max(crops.size(), lanes.size()); ++i) {
      out.emplace_back(crops[std::min(i, crops.size() - 1)], lanes[std::min(i, lanes.size() - 1)]);
    }
    return out;
  }
  for (double c : crops) {
    for (double r : lanes) out.emplace_back(c, r);
  }
  return out;
}

Expected<StructureResult> compute_structure(const OccupancyGrid& grid, const StructureOptions& o) {
  if (!grid.valid() || grid.width() < 3 || grid.height() < 3) {
    return Error{"structure map: the grid map is empty or invalid"};
  }
  if (const std::string bad = check(o); !bad.empty()) return Error{"structure map: bad " + bad};
  const double res = grid.resolution();
  cv::Mat value, known;
  to_mats(grid, &value, &known);
  // Cells without points inside the surveyed area (sparse clouds) are filled: the structure
  // map is defined wherever a 1 m closing of the known cells reaches.
  const int fill = std::max(1, static_cast<int>(std::lround(1.0 / res)) | 1);
  cv::morphologyEx(known, known, cv::MORPH_CLOSE, cv::Mat::ones(fill, fill, CV_8U));
  const auto dir = hough_direction(value, res);
  if (!dir) return Error{"no rows found: the grid map has no dominant line direction"};
  StructureResult out;
  out.direction = *dir;
  // Rotating by pi/2 - direction turns the rows onto +y (in grid cells; the grid's own yaw adds).
  const double alpha = kPi / 2.0 - *dir;
  const double c = std::cos(alpha), s = std::sin(alpha);
  const cv::Point2d centre(grid.width() / 2.0, grid.height() / 2.0);
  const int w =
      static_cast<int>(std::ceil(std::abs(c) * grid.width() + std::abs(s) * grid.height()));
  const int h =
      static_cast<int>(std::ceil(std::abs(s) * grid.width() + std::abs(c) * grid.height()));
  cv::Mat m = (cv::Mat_<double>(2, 3) << c, -s, 0, s, c, 0);
  m.at<double>(0, 2) = w / 2.0 - (c * centre.x - s * centre.y);
  m.at<double>(1, 2) = h / 2.0 - (s * centre.x + c * centre.y);
  cv::Mat rv, rk;
  cv::warpAffine(value, rv, m, cv::Size(w, h), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::warpAffine(known, rk, m, cv::Size(w, h), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  // Formula 2 summed over k is one correlation with the sum of the kernels; each kernel is a
  // wave across the rows times a box along them, so the sum is separable.
  const auto widths = kernel_widths(o);
  out.kernels = static_cast<int>(widths.size());
  const cv::Mat kx = summed_kernel(widths, res) / static_cast<double>(widths.size());
  const int along =
      std::max(1, static_cast<int>(std::lround((o.kernel_length + o.smoothing_length) / res)));
  const cv::Mat ky = cv::Mat::ones(along, 1, CV_32F) / static_cast<double>(along);
  cv::Mat corr;
  cv::sepFilter2D(rv, corr, CV_32F, kx, ky, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
  double lo = 0, hi = 0;
  cv::minMaxLoc(corr, &lo, &hi, nullptr, nullptr, rk);
  if (!(hi > lo)) return Error{"no rows found: the correlation is flat (no occupied cells)"};
  cv::Mat norm8, binary;
  corr = (corr - lo) / (hi - lo);
  corr.convertTo(norm8, CV_8U, 255.0);
  norm8.setTo(0, rk == 0);
  const int level = otsu_level(norm8, 12);  // over the cells the kernels reach (> 5 %)
  out.otsu_level = level / 255.0;
  cv::threshold(norm8, binary, level, 255, cv::THRESH_BINARY);
  const int close = std::max(1, static_cast<int>(std::lround(o.closing_size / res)));
  cv::morphologyEx(binary, binary, cv::MORPH_CLOSE, cv::Mat::ones(close, close, CV_8U));
  binary.setTo(0, rk == 0);
  // Rotated frame [m]: rotated pixel u sits at (u - (w, h) / 2) res around the pivot, the
  // map point of the grid pixel `centre` (pixel q's centre is at origin + (q + 0.5) res).
  if (std::abs(grid.geometry.origin.yaw) > 1e-9) {
    return Error{"structure map: grids with a yaw are not supported"};
  }
  out.pivot = Eigen::Vector2d(grid.geometry.origin.x + (centre.x + 0.5) * res,
                              grid.geometry.origin.y + (centre.y + 0.5) * res);
  out.rotation = alpha;
  out.rows =
      find_rows(binary, rk, res, o.crop_width_min, Eigen::Vector2d(-w / 2.0 * res, -h / 2.0 * res));
  if (out.rows.empty()) return Error{"no rows found: no crop row band in the structure map"};
  cv::Mat back;
  cv::warpAffine(binary, back, m, value.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP);
  out.map = OccupancyGrid::make(grid.geometry, OccupancyGrid::kUnknown);
  out.map.frame_id = grid.frame_id;
  out.map.geo = grid.geo;
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (known.at<std::uint8_t>(cy, cx))
        out.map.at(cx, cy) = back.at<std::uint8_t>(cy, cx) ? 100 : 0;
    }
  }
  return out;
}

}  // namespace agrimap::uav
