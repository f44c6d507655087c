#include "slam_export.h"

#include <cstdio>

#include "io/atomic_file.h"

namespace agrimap::afpcp {

std::string format_pgm(const OccupancyGrid& g) {
  std::string out =
      "P5\n" + std::to_string(g.width()) + " " + std::to_string(g.height()) + "\n255\n";
  out.reserve(out.size() + g.data.size());
  for (int y = g.height() - 1; y >= 0; --y) {
    for (int x = 0; x < g.width(); ++x) {
      const int v = g.at(x, y);
      out.push_back(static_cast<char>(v < 0 ? 205 : v >= 65 ? 0 : v <= 19 ? 254 : 205));
    }
  }
  return out;
}

std::string format_map_yaml(const OccupancyGrid& g, const std::string& image) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "image: %s\nmode: trinary\nresolution: %.6f\norigin: [%.6f, %.6f, %.6f]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                image.c_str(), g.resolution(), g.geometry.origin.x, g.geometry.origin.y,
                g.geometry.origin.yaw);
  return buf;
}

Expected<std::vector<std::string>> SlamExport::write(const std::string& dir,
                                                     pipeline::Context&) const {
  const std::string base = dir + "/";
  if (auto s = write_tum(trajectory_, base + "trajectory.tum"); !s.ok()) return Error{s.error()};
  if (auto s = io::write_file_atomically(base + "map.pgm", format_pgm(map_)); !s.ok()) {
    return Error{s.error()};
  }
  if (auto s = io::write_file_atomically(base + "map.yaml", format_map_yaml(map_, "map.pgm"));
      !s.ok()) {
    return Error{s.error()};
  }
  if (auto s = io::write_file_atomically(base + "slam_report.json", report_); !s.ok()) {
    return Error{s.error()};
  }
  return std::vector<std::string>{"trajectory.tum", "map.pgm", "map.yaml", "slam_report.json"};
}

std::size_t SlamExport::bytes() const {
  return sizeof(*this) + trajectory_.poses.size() * sizeof(Pose3) + map_.data.size() +
         report_.size();
}

}  // namespace agrimap::afpcp
