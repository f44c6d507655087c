#include "model/roi.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace agrimap {

bool Roi::contains(double x, double y, double z) const {
  if (x < min_x || x > max_x || y < min_y || y > max_y || z < min_z || z > max_z) return false;
  const double r = std::hypot(x, y);
  return r >= range_min && r <= range_max;
}

bool Roi::operator==(const Roi& o) const {
  return min_x == o.min_x && min_y == o.min_y && min_z == o.min_z && max_x == o.max_x &&
         max_y == o.max_y && max_z == o.max_z && range_min == o.range_min &&
         range_max == o.range_max && frame == o.frame;
}

std::string to_string(const Roi& roi) {
  std::ostringstream s;
  s.precision(17);
  s << roi.min_x << ',' << roi.min_y << ',' << roi.min_z << ',' << roi.max_x << ',' << roi.max_y
    << ',' << roi.max_z << ',' << roi.range_min << ',' << roi.range_max;
  return s.str();
}

Expected<Roi> parse_roi(const std::string& text) {
  std::vector<double> v;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(d)) {
      return Error{"ROI value '" + item + "' is not a finite number"};
    }
    v.push_back(d);
  }
  if (v.size() != 6 && v.size() != 8) {
    return Error{
        "ROI needs 6 or 8 comma-separated numbers "
        "(min_x,min_y,min_z,max_x,max_y,max_z[,range_min,range_max]), got " +
        std::to_string(v.size())};
  }
  Roi r;
  r.min_x = v[0], r.min_y = v[1], r.min_z = v[2], r.max_x = v[3], r.max_y = v[4], r.max_z = v[5];
  if (v.size() == 8) r.range_min = v[6], r.range_max = v[7];
  return r;
}

std::string check_roi(const Roi& r) {
  for (double d :
       {r.min_x, r.min_y, r.min_z, r.max_x, r.max_y, r.max_z, r.range_min, r.range_max}) {
    if (!std::isfinite(d)) return "ROI bounds must be finite";
  }
  if (r.min_x > r.max_x || r.min_y > r.max_y || r.min_z > r.max_z) {
    return "ROI minimum exceeds its maximum";
  }
  if (r.range_min < 0 || r.range_min > r.range_max) {
    return "ROI range limits must satisfy 0 <= range_min <= range_max";
  }
  return {};
}

}  // namespace agrimap
