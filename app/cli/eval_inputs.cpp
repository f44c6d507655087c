#include "eval_inputs.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "io/geo/geojson.h"
#include "io/grid/geotiff_reader.h"
#include "io/grid/grid_map_io.h"
#include "io/las/las_reader.h"
#include "model/text_fields.h"
#include "model/trajectory.h"

namespace agrimap::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool parse_point(const std::string& text, Eigen::Vector2d* p) {
  std::vector<double> v;
  std::string bad;
  if (!parse_number_fields(text, &v, &bad, false) || v.size() != 2) return false;
  *p = {v[0], v[1]};
  return true;
}

// Reads one value of a PCL field as a double.
double field_value(const std::uint8_t* at, std::uint8_t datatype) {
  auto get = [at](auto v) {
    std::memcpy(&v, at, sizeof(v));
    return static_cast<double>(v);
  };
  switch (datatype) {
    case pcl::PCLPointField::INT8:
      return get(std::int8_t{});
    case pcl::PCLPointField::UINT8:
      return get(std::uint8_t{});
    case pcl::PCLPointField::INT16:
      return get(std::int16_t{});
    case pcl::PCLPointField::UINT16:
      return get(std::uint16_t{});
    case pcl::PCLPointField::INT32:
      return get(std::int32_t{});
    case pcl::PCLPointField::UINT32:
      return get(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32:
      return get(float{});
    default:
      return get(double{});
  }
}

Expected<std::vector<double>> read_cloud_field(const std::string& path, const std::string& field) {
  if (!std::filesystem::exists(path)) return Error{path + ": no such file"};
  pcl::PCLPointCloud2 cloud;
  const std::string ext = lower_extension(path);
  int rc = -1;
  pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  if (ext == ".pcd") rc = pcl::io::loadPCDFile(path, cloud);
  if (ext == ".ply") rc = pcl::io::loadPLYFile(path, cloud);
  pcl::console::setVerbosityLevel(level);
  if (ext != ".pcd" && ext != ".ply") {
    return Error{path + ": ground labels are read from .las, .pcd or .ply files"};
  }
  if (rc < 0) return Error{path + ": cannot read the point cloud"};
  const auto it = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                               [&](const pcl::PCLPointField& f) { return f.name == field; });
  if (it == cloud.fields.end()) {
    std::string names;
    for (const auto& f : cloud.fields) names += (names.empty() ? "" : " ") + f.name;
    return Error{path + ": no field '" + field + "' (fields: " + names + ")"};
  }
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = field_value(cloud.data.data() + i * cloud.point_step + it->offset, it->datatype);
  }
  return values;
}

const std::map<std::string, eval::LabelClass>& class_names() {
  static const std::map<std::string, eval::LabelClass> names = {
      {"drivable", eval::LabelClass::kDrivable},
      {"crop_row", eval::LabelClass::kCropRow},
      {"crops", eval::LabelClass::kCrops},
      {"other_vegetation", eval::LabelClass::kOtherVegetation},
      {"obstacle", eval::LabelClass::kObstacle}};
  return names;
}

}  // namespace

nlohmann::json stats_json(const eval::Statistics& s) {
  return {{"max", s.max}, {"mean", s.mean}, {"median", s.median}, {"rmse", s.rmse},
          {"std", s.std}, {"min", s.min},   {"count", s.count}};
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "agrimap-cli: warning: " << w << "\n";
}

Expected<OccupancyGrid> read_map_file(const std::string& path) {
  if (!std::filesystem::exists(path)) return Error{path + ": no such file"};
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return io::read_nav2_map(path);
  if (ext == ".tif" || ext == ".tiff") return io::read_geotiff_grid(path);
  return Error{path + ": expected a Nav2 map .yaml or an occupancy GeoTIFF .tif"};
}

Expected<eval::LabelRaster> read_label_raster(const std::string& path) {
  if (!std::filesystem::exists(path)) return Error{path + ": no such file"};
  auto raster = io::read_byte_raster(path);
  if (!raster.ok()) return Error{raster.error()};
  return eval::LabelRaster{raster->geometry, std::move(raster->values)};
}

Expected<eval::LabelCodes> parse_label_codes(const std::string& text) {
  eval::LabelCodes codes;
  codes.classes.clear();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const auto eq = item.find('=');
    const auto cls =
        eq == std::string::npos ? class_names().end() : class_names().find(item.substr(eq + 1));
    int code = -1;
    try {
      std::size_t used = 0;
      code = eq == std::string::npos ? -1 : std::stoi(item.substr(0, eq), &used);
      if (used != eq) code = -1;
    } catch (const std::exception&) {
      code = -1;
    }
    if (code < 0 || code > 255 || cls == class_names().end()) {
      return Error{"'" + item +
                   "': expected code=class with code 0..255 and class drivable, crop_row, crops, "
                   "other_vegetation or obstacle"};
    }
    codes.classes[code] = cls->second;
    start = end + 1;
  }
  return codes;
}

Expected<std::vector<NamedPolygon>> read_row_polygons(const std::string& geojson) {
  if (!std::filesystem::exists(geojson)) return Error{geojson + ": no such file"};
  auto features = io::read_geojson_features(geojson);
  if (!features.ok()) return Error{features.error()};
  std::vector<NamedPolygon> rows;
  for (const auto& f : *features) {
    if (f.geometry_type != "Polygon" && f.geometry_type != "MultiPolygon") continue;
    for (std::size_t i = 0; i < f.parts.size(); ++i) {
      rows.push_back({f.parts.size() == 1 ? f.name : f.name + "/" + std::to_string(i), f.parts[i]});
    }
  }
  if (rows.empty()) return Error{geojson + ": no Polygon or MultiPolygon feature"};
  return rows;
}

Expected<eval::Polyline> parse_polygon_flag(const std::string& text) {
  eval::Polyline ring;
  std::size_t start = text.find_first_not_of(' ');
  while (start != std::string::npos) {
    const std::size_t end = text.find(' ', start);
    const std::string item = text.substr(start, end - start);
    Eigen::Vector2d p;
    if (!parse_point(item, &p)) return Error{"'" + item + "' is not a vertex x,y"};
    ring.push_back(p);
    start = end == std::string::npos ? end : text.find_first_not_of(' ', end);
  }
  if (ring.size() < 3) return Error{"'" + text + "': a row polygon needs at least 3 vertices"};
  return ring;
}

Expected<std::vector<eval::Polyline>> read_path_file(const std::string& path) {
  if (!std::filesystem::exists(path)) return Error{path + ": no such file"};
  const std::string ext = lower_extension(path);
  if (ext == ".geojson" || ext == ".json") return io::read_geojson_parts(path, "line");
  if (ext == ".tum" || ext == ".txt") {
    auto trajectory = read_tum(path);
    if (!trajectory.ok()) return Error{trajectory.error()};
    eval::Polyline line;
    for (const auto& p : trajectory->poses) line.push_back(p.position().head<2>());
    if (line.empty()) return Error{path + ": the trajectory has no pose"};
    return std::vector<eval::Polyline>{line};
  }
  if (ext != ".csv") return Error{path + ": expected a path as .geojson, .csv or .tum"};
  std::ifstream in(path);
  std::string line;
  std::size_t xcol = 0, ycol = 1, number = 0;
  eval::Polyline points;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::string bad;
    if (!parse_number_fields(line, &v, &bad, false)) {
      if (number != 1)
        return Error{path + ":" + std::to_string(number) + ": bad number '" + bad + "'"};
      // A header: find the x and y columns.
      std::vector<std::string> names;
      std::size_t start = 0;
      while (start <= line.size()) {
        const std::size_t end = std::min(line.find(',', start), line.size());
        std::string name = line.substr(start, end - start);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t\r") + 1);
        names.push_back(name);
        start = end + 1;
      }
      const auto x = std::find(names.begin(), names.end(), "x");
      const auto y = std::find(names.begin(), names.end(), "y");
      if (x == names.end() || y == names.end()) {
        return Error{path + ":1: the header names no 'x' and 'y' columns"};
      }
      xcol = static_cast<std::size_t>(x - names.begin());
      ycol = static_cast<std::size_t>(y - names.begin());
      continue;
    }
    if (v.size() <= std::max(xcol, ycol)) {
      return Error{path + ":" + std::to_string(number) + ": too few columns"};
    }
    points.emplace_back(v[xcol], v[ycol]);
  }
  if (points.empty()) return Error{path + ": the path has no point"};
  return std::vector<eval::Polyline>{points};
}

bool is_las_file(const std::string& path) { return lower_extension(path) == ".las"; }

Expected<std::vector<bool>> read_ground_labels(const std::string& path, const std::string& field,
                                               const std::vector<int>& ground_classes) {
  std::vector<double> values;
  if (is_las_file(path)) {
    if (field != "classification") {
      return Error{path + ": LAS files carry labels in 'classification', not '" + field + "'"};
    }
    if (!std::filesystem::exists(path)) return Error{path + ": no such file"};
    auto las = io::read_las(path);
    if (!las.ok()) return Error{las.error()};
    values.assign(las->classification.begin(), las->classification.end());
  } else {
    auto read = read_cloud_field(path, field);
    if (!read.ok()) return Error{read.error()};
    values = std::move(*read);
  }
  std::vector<bool> ground(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!std::isfinite(v) || v != std::floor(v)) {
      return Error{path + ": field '" + field + "' of point " + std::to_string(i) +
                   " is not an integer class"};
    }
    ground[i] = std::find(ground_classes.begin(), ground_classes.end(), static_cast<int>(v)) !=
                ground_classes.end();
  }
  return ground;
}

}  // namespace agrimap::cli
