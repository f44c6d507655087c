// The files `agrimap-cli eval map|lanes|ground` read, turned into core/eval inputs. Every
// error is one line naming the file (and the key, field or line).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "eval/grid_labels.h"
#include "eval/path_metrics.h"
#include "eval/statistics.h"
#include "model/expected.h"
#include "model/occupancy_grid.h"

namespace agrimap::cli {

// {max, mean, median, rmse, std, min, count} of a statistics record.
nlohmann::json stats_json(const eval::Statistics& s);
// One "agrimap-cli: warning: ..." line on stderr per warning.
void print_warnings(const std::vector<std::string>& warnings);

// A Nav2 map (.yaml / .yml with its PGM) or an occupancy GeoTIFF (.tif / .tiff).
Expected<OccupancyGrid> read_map_file(const std::string& path);
// A label raster (GeoTIFF or any single-band integer raster GDAL reads).
Expected<eval::LabelRaster> read_label_raster(const std::string& path);
// "code=class,..." with classes drivable, crop_row, crops, other_vegetation, obstacle.
Expected<eval::LabelCodes> parse_label_codes(const std::string& text);

// Named polygons: the outer rings of the (Multi)Polygon features of a GeoJSON file.
struct NamedPolygon {
  std::string name;
  eval::Polyline ring;
};
Expected<std::vector<NamedPolygon>> read_row_polygons(const std::string& geojson);
// "x,y x,y x,y ..." (at least 3 vertices) from a --row flag.
Expected<eval::Polyline> parse_polygon_flag(const std::string& text);

// Paths: GeoJSON (Multi)LineStrings, a CSV with x and y columns (a header naming them, else
// the first two columns; agrimap's trajectory CSV works as is), or a TUM trajectory (.tum).
Expected<std::vector<eval::Polyline>> read_path_file(const std::string& path);

// Per-point ground labels (true = ground) of a point cloud. LAS: the ASPRS classification
// field. PCD / PLY: the integer (or integral float) field `field`. A point is ground when its
// value is one of `ground_classes`.
Expected<std::vector<bool>> read_ground_labels(const std::string& path, const std::string& field,
                                               const std::vector<int>& ground_classes);
// The default field and ground classes of a file: LAS classification {2}, PCD/PLY label {1}.
bool is_las_file(const std::string& path);

}  // namespace agrimap::cli
