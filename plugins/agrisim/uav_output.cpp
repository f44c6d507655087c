#include "uav_output.h"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "io/grid/geotiff_writer.h"
#include "io/las/las_writer.h"

namespace agrimap::agrisim {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v);  // millimetres, like RTK-GNSS
  return buf;
}

std::string poles_csv(const UavScene& s) {
  std::string out = "id,row,easting,northing,elevation,height\n";
  for (const auto& p : s.poles) {
    out += std::to_string(p.id) + "," + std::to_string(p.row) + "," + number(p.position.x()) + "," +
           number(p.position.y()) + "," + number(p.position.z()) + "," + number(p.height) + "\n";
  }
  return out;
}

// Centre lanes as GeoJSON LineStrings in the scene's CRS, named by the 2008 "crs" member
// that GDAL and QGIS read (RFC 7946 allows only WGS 84; a projected CRS needs the member).
std::string lanes_geojson(const UavScene& s) {
  nlohmann::json features = nlohmann::json::array();
  for (std::size_t i = 0; i < s.lanes.size(); ++i) {
    nlohmann::json coords = nlohmann::json::array();
    for (const auto& p : s.lanes[i]) {
      coords.push_back({std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});
    }
    features.push_back({{"type", "Feature"},
                        {"properties", {{"lane", i + 1}, {"between_rows", {i, i + 1}}}},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
  }
  return nlohmann::json{{"type", "FeatureCollection"},
                        {"name", "reference_centre_lanes"},
                        {"crs",
                         {{"type", "name"},
                          {"properties",
                           {{"name", "urn:ogc:def:crs:EPSG::" + std::to_string(s.config.epsg)}}}}},
                        {"features", features}}
             .dump(1) +
         "\n";
}

class UavExport : public agrimap::pipeline::Exportable {
 public:
  explicit UavExport(UavScene s) : s_(std::move(s)) {}
  agrimap::Expected<std::vector<std::string>> write(const std::string& dir,
                                                    agrimap::pipeline::Context&) const override {
    const std::string base = dir + "/";
    agrimap::io::LasWriteOptions o;
    o.point_format = 7;
    o.epsg = s_.config.epsg;
    o.creation_year = 2026;  // fixed, so that the same seed gives the same bytes
    o.creation_day = 1;
    for (auto st : {agrimap::io::write_las(base + "uav.las", s_.cloud, o),
                    agrimap::io::write_file_atomically(base + "poles.csv", poles_csv(s_)),
                    agrimap::io::write_geotiff(s_.labels, base + "labels.tif"),
                    agrimap::io::write_file_atomically(base + "lanes.geojson", lanes_geojson(s_)),
                    agrimap::io::write_file_atomically(base + "scene.json",
                                                       describe_uav(s_).dump(2) + "\n")}) {
      if (!st.ok()) return agrimap::Error{st.error()};
    }
    return std::vector<std::string>{"uav.las", "poles.csv", "labels.tif", "lanes.geojson",
                                    "scene.json"};
  }
  std::size_t bytes() const override {
    return sizeof(*this) + agrimap::product_bytes(s_.cloud.frame) + s_.cloud.rgb.size() * 6 +
           s_.cloud.classification.size() + agrimap::product_bytes(s_.labels);
  }

 private:
  UavScene s_;
};

}  // namespace

nlohmann::json describe_uav(const UavScene& s) {
  const UavConfig& c = s.config;
  return {{"scene", "uav"},
          {"crop", c.crop},
          {"crs", "EPSG:" + std::to_string(c.epsg)},
          {"field_corner", {c.easting, c.northing, c.elevation}},
          {"row_bearing", c.row_bearing},
          {"rows", s.rows},
          {"row_length", c.row_length},
          {"row_spacing", c.row_spacing},
          {"plant_spacing", c.plant_spacing},
          {"plants", s.plants},
          {"missing_plants", s.missing},
          {"poles", s.poles.size()},
          {"lanes", s.lanes.size()},
          {"surveyed_area_m2", s.surveyed_area},
          {"points", s.cloud.frame.cloud ? s.cloud.frame.cloud->size() : 0},
          {"density_requested", c.density},
          {"density_achieved",
           s.cloud.frame.cloud ? static_cast<double>(s.cloud.frame.cloud->size()) / s.surveyed_area
                               : 0.0},
          {"noise", c.noise},
          {"las_classes",
           {{"2", "ground"},
            {"3", "grass (low vegetation)"},
            {"4", "other vegetation"},
            {"5", "crop (leaves, branches, trunks)"},
            {"64", "trellis pole"}}},
          {"raster",
           {{"file", "labels.tif"},
            {"resolution", c.raster_resolution},
            {"classes",
             {{"1", "drivable"},
              {"2", "crop row"},
              {"3", "crops"},
              {"4", "other vegetation"},
              {"5", "obstacle"},
              {"255", "outside the field (nodata)"}}}}},
          {"files",
           {{"cloud", "uav.las"},
            {"poles", "poles.csv"},
            {"labels", "labels.tif"},
            {"lanes", "lanes.geojson"}}},
          {"seed", c.seed}};
}

agrimap::pipeline::ExportablePtr make_uav_exportable(UavScene scene) {
  return std::make_shared<UavExport>(std::move(scene));
}

}  // namespace agrimap::agrisim
