// The plots of a sweep: one PNG per (metric, varied key), the metric's mean over the other
// keys and the recordings against the key's values, drawn with OpenCV (axes, ticks, labels).
#pragma once

#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::cli {

// One line of a plot: x labels in the order given, y the mean there (NaN: no value).
struct PlotSeries {
  std::string title;   // "trajectory.path_length_m"
  std::string x_name;  // the varied key
  std::vector<std::string> x;
  std::vector<double> y;
};

// Writes `s` as a 640x400 PNG at `path`; x is numeric when every label is a number (spaced
// by value), else categorical. Errors name the file.
Status write_plot_png(const PlotSeries& s, const std::string& path);

}  // namespace agrimap::cli
