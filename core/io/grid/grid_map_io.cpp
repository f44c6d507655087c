#include "io/grid/grid_map_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <yaml-cpp/yaml.h>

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

// Reads `key` of a YAML map as T; errors name the file and the key.
template <typename T>
Expected<T> yaml_value(const YAML::Node& root, const char* key, const std::string& path,
                       const char* what) {
  const YAML::Node node = root[key];
  if (!node) return Error{path + ": missing key '" + key + "'"};
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    return Error{path + ": key '" + key + "' must be " + what};
  }
}

Expected<Nav2MapParams> yaml_params(const YAML::Node& root, const std::string& path) {
  Nav2MapParams p;
  if (root["mode"]) {
    auto mode = yaml_value<std::string>(root, "mode", path, "a string");
    if (!mode.ok()) return Error{mode.error()};
    if (*mode != "trinary" && *mode != "scale" && *mode != "raw") {
      return Error{path + ": key 'mode' must be trinary, scale or raw, not '" + *mode + "'"};
    }
    p.mode = *mode;
  }
  if (root["negate"]) {
    auto negate = yaml_value<int>(root, "negate", path, "0 or 1");
    if (!negate.ok()) return Error{negate.error()};
    if (*negate != 0 && *negate != 1) return Error{path + ": key 'negate' must be 0 or 1"};
    p.negate = *negate == 1;
  }
  for (auto [key, value] : {std::pair{"occupied_thresh", &p.occupied_thresh},
                            std::pair{"free_thresh", &p.free_thresh}}) {
    if (!root[key]) continue;
    auto v = yaml_value<double>(root, key, path, "a number");
    if (!v.ok()) return Error{v.error()};
    if (!(*v >= 0.0 && *v <= 1.0)) return Error{path + ": key '" + key + "' must be in 0..1"};
    *value = *v;
  }
  if (p.mode == "scale" && !(p.free_thresh < p.occupied_thresh)) {
    return Error{path + ": free_thresh must be below occupied_thresh in scale mode"};
  }
  return p;
}

}  // namespace

std::uint8_t pgm_pixel(std::int8_t v) {
  if (v < 0) return kPgmUnknown;
  if (v >= static_cast<int>(std::lround(kNav2OccupiedThresh * 100))) return kPgmOccupied;
  if (v < static_cast<int>(std::ceil(kNav2FreeThresh * 100))) return kPgmFree;  // <= 19
  return kPgmUnknown;
}

std::int8_t nav2_occupancy(std::uint8_t pixel) { return nav2_occupancy(pixel, Nav2MapParams{}); }

std::int8_t nav2_occupancy(std::uint8_t pixel, const Nav2MapParams& params) {
  if (params.mode == "raw") return pixel <= 100 ? static_cast<std::int8_t>(pixel) : -1;
  const double occ = (params.negate ? pixel : 255.0 - pixel) / 255.0;
  if (occ > params.occupied_thresh) return 100;
  if (occ < params.free_thresh) return 0;
  if (params.mode != "scale") return -1;
  const double ratio = (occ - params.free_thresh) / (params.occupied_thresh - params.free_thresh);
  return static_cast<std::int8_t>(std::lround(ratio * 100.0));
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

Expected<OccupancyGrid> read_nav2_map(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    return Error{yaml_path + ": cannot open"};
  } catch (const YAML::Exception& e) {
    return Error{yaml_path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + ")"};
  }
  if (!root.IsMap()) return Error{yaml_path + ": not a Nav2 map YAML (expected a mapping)"};
  auto image = yaml_value<std::string>(root, "image", yaml_path, "a file name");
  if (!image.ok()) return Error{image.error()};
  auto resolution = yaml_value<double>(root, "resolution", yaml_path, "a number");
  if (!resolution.ok()) return Error{resolution.error()};
  if (!(*resolution > 0.0) || !std::isfinite(*resolution)) {
    return Error{yaml_path + ": key 'resolution' must be positive"};
  }
  auto origin = yaml_value<std::vector<double>>(root, "origin", yaml_path, "[x, y, yaw]");
  if (!origin.ok()) return Error{origin.error()};
  if (origin->size() != 3) return Error{yaml_path + ": key 'origin' must be [x, y, yaw]"};
  auto params = yaml_params(root, yaml_path);
  if (!params.ok()) return Error{params.error()};

  std::filesystem::path image_path(*image);
  if (image_path.is_relative())
    image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  auto pgm = read_pgm(image_path.string());
  if (!pgm.ok()) return Error{yaml_path + ": image: " + pgm.error()};
  GridGeometry g;
  g.width = pgm->width;
  g.height = pgm->height;
  g.resolution = *resolution;
  g.origin = Pose2{(*origin)[0], (*origin)[1], (*origin)[2]};
  OccupancyGrid grid = OccupancyGrid::make(g);
  for (int row = 0; row < g.height; ++row) {
    const int cy = g.height - 1 - row;
    for (int cx = 0; cx < g.width; ++cx) {
      const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width) +
                            static_cast<std::size_t>(cx);
      grid.at(cx, cy) = nav2_occupancy(pgm->pixels[i], *params);
    }
  }
  return grid;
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
