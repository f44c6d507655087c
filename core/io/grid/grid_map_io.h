// OccupancyGrid <-> the map files of ROS's map_server / Nav2's nav2_map_server: a binary PGM
// (P5) image plus a YAML description. Conventions are Nav2's (trinary mode, negate 0):
//   occupied (value >= 65 %) -> 0 (black), free (value <= 19 %) -> 254 (white, the value
//   Nav2's map_saver writes), unknown or in between -> 205.
// Image row 0 is the top of the map (largest y), so grid rows are written last to first.
// Reading takes any Nav2 map YAML (trinary, scale or raw mode, negate, its own thresholds)
// with a PGM image; the YAML is parsed with yaml-cpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/provenance.h"
#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::io {

inline constexpr std::uint8_t kPgmOccupied = 0;
inline constexpr std::uint8_t kPgmFree = 254;
inline constexpr std::uint8_t kPgmUnknown = 205;
inline constexpr double kNav2OccupiedThresh = 0.65;
inline constexpr double kNav2FreeThresh = 0.196;

// An 8-bit grey image, row 0 at the top.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, width * height
};

// The PGM pixel of an occupancy value [-1, 100] (see the file comment).
std::uint8_t pgm_pixel(std::int8_t occupancy);
// What Nav2's map_server makes of a pixel in trinary mode with the thresholds above:
// 100, 0 or -1 (unknown).
std::int8_t nav2_occupancy(std::uint8_t pixel);

// How Nav2's map_server turns image pixels into occupancy (the keys of its map YAML).
struct Nav2MapParams {
  std::string mode = "trinary";  // trinary | scale | raw
  bool negate = false;
  double occupied_thresh = kNav2OccupiedThresh;
  double free_thresh = kNav2FreeThresh;
};
// Occupancy of one grey pixel as Nav2 computes it: occ = (255 - p) / 255 (p when negated);
// occ > occupied_thresh -> 100, occ < free_thresh -> 0, otherwise -1 in trinary mode and
// the linear ratio between the thresholds (0..100) in scale mode; raw mode keeps p (0..100,
// larger values unknown).
std::int8_t nav2_occupancy(std::uint8_t pixel, const Nav2MapParams& params);

// The grid as a P5 PGM image (bytes), flipped so the top row is the largest y.
Expected<std::string> format_pgm(const OccupancyGrid& grid);
// Reads a binary (P5) 8-bit PGM; comments in the header are skipped. Errors name the file.
Expected<GreyImage> read_pgm(const std::string& path);
// The Nav2 map YAML for a grid whose image file is `image` (a path relative to the YAML),
// provenance as leading '#' comment lines.
std::string format_nav2_yaml(const OccupancyGrid& grid, const std::string& image,
                             const ExportProvenance& provenance);
// Reads a Nav2 map YAML and its PGM image (path relative to the YAML unless absolute) into a
// grid; the map is in frame "map". Errors name the file and the key (missing `image`,
// `resolution` or `origin`, wrong types, unknown mode, thresholds outside 0..1).
Expected<OccupancyGrid> read_nav2_map(const std::string& yaml_path);
// Writes `<base>.pgm` and `<base>.yaml`, each atomically; returns both paths (pgm first).
Expected<std::vector<std::string>> write_nav2_map(const OccupancyGrid& grid,
                                                  const std::string& base,
                                                  const ExportProvenance& provenance = {});

}  // namespace agrimap::io
