#include "sweep_plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace agrimap::cli {
namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kLine(180, 110, 30);
constexpr int kW = 640, kH = 400, kLeft = 90, kRight = 24, kTop = 40, kBottom = 70;

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, bool centre = false,
          bool right = false) {
  int base = 0;
  const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  if (centre) at.x -= size.width / 2;
  if (right) at.x -= size.width;
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

// Positions of the x labels in [0, 1]: by value when all are numbers, else evenly.
std::vector<double> x_positions(const std::vector<std::string>& labels) {
  std::vector<double> v;
  for (const auto& l : labels) {
    char* end = nullptr;
    const double d = std::strtod(l.c_str(), &end);
    if (end == l.c_str() || *end != '\0' || !std::isfinite(d)) break;
    v.push_back(d);
  }
  const bool numeric = v.size() == labels.size() && labels.size() > 1;
  const double lo = numeric ? *std::min_element(v.begin(), v.end()) : 0.0;
  const double hi = numeric ? *std::max_element(v.begin(), v.end()) : 0.0;
  std::vector<double> pos;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (numeric && hi > lo) {
      pos.push_back((v[i] - lo) / (hi - lo));
    } else {
      pos.push_back(labels.size() > 1 ? double(i) / double(labels.size() - 1) : 0.5);
    }
  }
  return pos;
}

}  // namespace

Status write_plot_png(const PlotSeries& s, const std::string& path) {
  cv::Mat img(kH, kW, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = INFINITY, hi = -INFINITY;
  for (double y : s.y) {
    if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {  // a flat line: a band around it
    const double pad = std::max(std::abs(hi) * 0.05, 1e-9);
    lo -= pad, hi += pad;
  }
  const double margin = (hi - lo) * 0.08;  // points clear of the frame
  lo -= margin, hi += margin;
  const int pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  const auto px = [&](double f) {
    return kLeft + static_cast<int>(std::lround((0.06 + 0.88 * f) * pw));
  };
  const auto py = [&](double y) {
    return kTop + ph - static_cast<int>(std::lround((y - lo) / (hi - lo) * ph));
  };
  for (int t = 0; t <= 4; ++t) {  // y ticks with grid lines
    const double y = lo + (hi - lo) * t / 4.0;
    cv::line(img, {kLeft, py(y)}, {kLeft + pw, py(y)}, kGrid, 1);
    cv::line(img, {kLeft - 5, py(y)}, {kLeft, py(y)}, kInk, 1);
    text(img, tick_text(y), {kLeft - 8, py(y) + 5}, 0.42, false, true);
  }
  const auto pos = x_positions(s.x);
  for (std::size_t i = 0; i < s.x.size(); ++i) {  // x ticks at the values
    const int x = px(pos[i]);
    cv::line(img, {x, kTop + ph}, {x, kTop + ph + 5}, kInk, 1);
    text(img, s.x[i], {x, kTop + ph + 22}, 0.42, true);
  }
  cv::rectangle(img, {kLeft, kTop}, {kLeft + pw, kTop + ph}, kInk, 1);
  std::vector<cv::Point> points;
  for (std::size_t i = 0; i < s.y.size() && i < pos.size(); ++i) {
    if (std::isfinite(s.y[i])) points.emplace_back(px(pos[i]), py(s.y[i]));
  }
  if (points.size() > 1) cv::polylines(img, points, false, kLine, 2, cv::LINE_AA);
  for (const auto& p : points) cv::circle(img, p, 4, kLine, cv::FILLED, cv::LINE_AA);
  text(img, s.title + " (mean)", {kW / 2, kTop - 14}, 0.55, true);
  text(img, s.x_name, {kLeft + pw / 2, kH - 18}, 0.5, true);
  try {
    if (!cv::imwrite(path, img)) return Error{path + ": cannot write the plot"};
  } catch (const cv::Exception& e) {
    return Error{path + ": cannot write the plot (" + e.what() + ")"};
  }
  return {};
}

}  // namespace agrimap::cli
