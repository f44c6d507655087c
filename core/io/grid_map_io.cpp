#include "io/grid_map_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/atomic_file.h"

namespace agrimap::io {
namespace {

void append_number(std::string* s, double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  s->append(buf, ec == std::errc() ? ptr : buf);
}

// Skips whitespace and '#' comments of a PGM header; returns false at the end of the data.
bool skip_space(const std::string& d, std::size_t* p) {
  while (*p < d.size()) {
    if (d[*p] == '#') {
      while (*p < d.size() && d[*p] != '\n') ++*p;
    } else if (std::isspace(static_cast<unsigned char>(d[*p]))) {
      ++*p;
    } else {
      return true;
    }
  }
  return false;
}

bool read_int(const std::string& d, std::size_t* p, int* v) {
  if (!skip_space(d, p)) return false;
  const auto [ptr, ec] = std::from_chars(d.data() + *p, d.data() + d.size(), *v);
  if (ec != std::errc() || *v < 0) return false;
  *p = static_cast<std::size_t>(ptr - d.data());
  return true;
}

}  // namespace

std::uint8_t pgm_pixel(std::int8_t v) {
  if (v < 0) return kPgmUnknown;
  if (v >= static_cast<int>(std::lround(kNav2OccupiedThresh * 100))) return kPgmOccupied;
  if (v < static_cast<int>(std::ceil(kNav2FreeThresh * 100))) return kPgmFree;  // <= 19
  return kPgmUnknown;
}

std::int8_t nav2_occupancy(std::uint8_t pixel) {
  const double occ = (255.0 - pixel) / 255.0;  // negate 0
  if (occ > kNav2OccupiedThresh) return 100;
  if (occ < kNav2FreeThresh) return 0;
  return -1;
}

Expected<std::string> format_pgm(const OccupancyGrid& grid) {
  if (!grid.valid() || grid.width() <= 0 || grid.height() <= 0) {
    return Error{"occupancy grid is empty or its data does not match its size"};
  }
  std::string s =
      "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  const std::size_t header = s.size();
  s.resize(header + grid.geometry.cell_count());
  std::size_t o = header;
  for (int row = 0; row < grid.height(); ++row) {
    const int cy = grid.height() - 1 - row;
    for (int cx = 0; cx < grid.width(); ++cx) {
      s[o++] = static_cast<char>(pgm_pixel(grid.at(cx, cy)));
    }
  }
  return s;
}

Expected<GreyImage> read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open"};
  const std::string d{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (d.size() < 2 || d[0] != 'P' || d[1] != '5') return Error{path + ": not a binary PGM (P5)"};
  std::size_t p = 2;
  GreyImage img;
  int maxval = 0;
  if (!read_int(d, &p, &img.width) || !read_int(d, &p, &img.height) || !read_int(d, &p, &maxval)) {
    return Error{path + ": bad PGM header"};
  }
  if (maxval < 1 || maxval > 255) return Error{path + ": only 8-bit PGM is supported"};
  ++p;  // the single whitespace byte after maxval
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  if (p > d.size() || d.size() - p < n) return Error{path + ": PGM pixel data is truncated"};
  img.pixels.assign(d.begin() + static_cast<std::ptrdiff_t>(p),
                    d.begin() + static_cast<std::ptrdiff_t>(p + n));
  return img;
}

std::string format_nav2_yaml(const OccupancyGrid& grid, const std::string& image,
                             const ExportProvenance& provenance) {
  std::string s;
  s += provenance_comments(provenance, "# ");
  s += "image: " + image + "\nresolution: ";
  append_number(&s, grid.resolution());
  s += "\norigin: [";
  append_number(&s, grid.geometry.origin.x);
  s += ", ";
  append_number(&s, grid.geometry.origin.y);
  s += ", ";
  append_number(&s, grid.geometry.origin.yaw);
  s += "]\nnegate: 0\noccupied_thresh: ";
  append_number(&s, kNav2OccupiedThresh);
  s += "\nfree_thresh: ";
  append_number(&s, kNav2FreeThresh);
  s += "\nmode: trinary\n";
  return s;
}

Expected<std::vector<std::string>> write_nav2_map(const OccupancyGrid& grid,
                                                  const std::string& base,
                                                  const ExportProvenance& provenance) {
  auto pgm = format_pgm(grid);
  if (!pgm.ok()) return Error{base + ".pgm: " + pgm.error()};
  const std::string pgm_path = base + ".pgm", yaml_path = base + ".yaml";
  if (auto s = write_file_atomically(pgm_path, *pgm); !s.ok()) return Error{s.error()};
  const std::string image = std::filesystem::path(pgm_path).filename().string();
  if (auto s = write_file_atomically(yaml_path, format_nav2_yaml(grid, image, provenance));
      !s.ok()) {
    return Error{s.error()};
  }
  return std::vector<std::string>{pgm_path, yaml_path};
}

}  // namespace agrimap::io
