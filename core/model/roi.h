// Region of interest: an axis-aligned box in a named frame plus horizontal range limits.
#pragma once

#include <string>

#include "model/expected.h"

namespace agrimap {

struct Roi {
  double min_x = -1e3, min_y = -1e3, min_z = -1e3;  // [m] box corner in `frame`
  double max_x = 1e3, max_y = 1e3, max_z = 1e3;     // [m] box corner in `frame`
  double range_min = 0.0;                           // [m] horizontal range from the origin
  double range_max = 1e3;                           // [m]
  std::string frame = "sensor";

  bool contains(double x, double y, double z) const;
  bool operator==(const Roi& o) const;
  bool operator!=(const Roi& o) const { return !(*this == o); }
};

// "min_x,min_y,min_z,max_x,max_y,max_z[,range_min,range_max]" (metres).
std::string to_string(const Roi& roi);
Expected<Roi> parse_roi(const std::string& text);
// An empty string when the ROI is consistent, otherwise why not.
std::string check_roi(const Roi& roi);

}  // namespace agrimap
