#include "io/grid/geotiff_writer.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "io/atomic_file.h"
#include "io/grid/grid_map_io.h"
#include "pipeline/version.h"

namespace agrimap::io {
namespace {

// Collects GDAL's first failure on this thread instead of letting it print to stderr.
class GdalErrorTrap {
 public:
  GdalErrorTrap() {
    CPLErrorReset();
    CPLPushErrorHandlerEx(&GdalErrorTrap::handler, this);
  }
  ~GdalErrorTrap() { CPLPopErrorHandler(); }
  GdalErrorTrap(const GdalErrorTrap&) = delete;
  GdalErrorTrap& operator=(const GdalErrorTrap&) = delete;
  bool failed() const { return !message_.empty(); }
  std::string message() const { return message_.empty() ? "unknown GDAL error" : message_; }

 private:
  static void CPL_STDCALL handler(CPLErr level, CPLErrorNum, const char* msg) {
    auto* self = static_cast<GdalErrorTrap*>(CPLGetErrorHandlerUserData());
    if (self && level >= CE_Failure && self->message_.empty()) self->message_ = msg ? msg : "";
  }
  std::string message_;
};

Status set_crs(GDALDataset* ds, const OccupancyGrid& grid) {
  OGRSpatialReference srs;
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (grid.geo && !grid.geo->wkt.empty()) {
    if (srs.importFromWkt(grid.geo->wkt.c_str()) != OGRERR_NONE) {
      return Error{"the grid's georeference WKT is not a valid CRS"};
    }
  } else if (grid.geo && grid.geo->epsg > 0) {
    if (srs.importFromEPSG(grid.geo->epsg) != OGRERR_NONE) {
      return Error{"unknown EPSG code " + std::to_string(grid.geo->epsg)};
    }
  } else {
    srs.SetLocalCS(grid.frame_id.empty() ? "map" : grid.frame_id.c_str());
    srs.SetLinearUnits(SRS_UL_METER, 1.0);
    ds->SetMetadataItem("AGRIMAP_CRS_NOTE",
                        "not georeferenced: coordinates are metres in the robot's map frame");
  }
  if (ds->SetSpatialRef(&srs) != CE_None) return Error{"GDAL refused the CRS"};
  return {};
}

void set_provenance(GDALDataset* ds, const ExportProvenance& p) {
  const std::string version = p.agrimap_version.empty() ? kVersion : p.agrimap_version;
  ds->SetMetadataItem("TIFFTAG_SOFTWARE", ("agrimap " + version).c_str());
  ds->SetMetadataItem("AGRIMAP_VERSION", version.c_str());
  if (!p.pipeline.empty()) ds->SetMetadataItem("AGRIMAP_PIPELINE", p.pipeline.c_str());
  if (!p.parameters_json.empty()) {
    ds->SetMetadataItem("AGRIMAP_PARAMETERS", p.parameters_json.c_str());
  }
  std::string hashes;
  for (const auto& [path, hash] : p.input_hashes) {
    hashes += (hashes.empty() ? "" : ";") + path + "=" + hash;
  }
  if (!hashes.empty()) ds->SetMetadataItem("AGRIMAP_INPUT_HASHES", hashes.c_str());
}

Status write_to(const OccupancyGrid& grid, const std::string& tmp,
                const ExportProvenance& provenance) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  GdalErrorTrap trap;
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) return Error{"GDAL has no GTiff driver"};
  char** options = nullptr;
  options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
  GDALDataset* ds = driver->Create(tmp.c_str(), grid.width(), grid.height(), 1, GDT_Byte, options);
  CSLDestroy(options);
  if (!ds) return Error{trap.message()};
  auto gt = grid_geotransform(grid.geometry);
  Status s;
  if (ds->SetGeoTransform(gt.data()) != CE_None) s = Error{"GDAL refused the geotransform"};
  if (s.ok()) s = set_crs(ds, grid);
  set_provenance(ds, provenance);
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (s.ok()) band->SetNoDataValue(kGeoTiffNoData);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(grid.width()));
  for (int r = 0; s.ok() && r < grid.height(); ++r) {
    const int cy = grid.height() - 1 - r;
    for (int cx = 0; cx < grid.width(); ++cx) {
      const std::int8_t v = grid.at(cx, cy);
      row[static_cast<std::size_t>(cx)] = v < 0 ? kGeoTiffNoData : static_cast<std::uint8_t>(v);
    }
    if (band->RasterIO(GF_Write, 0, r, grid.width(), 1, row.data(), grid.width(), 1, GDT_Byte, 0, 0,
                       nullptr) != CE_None) {
      s = Error{trap.message()};
    }
  }
  GDALClose(ds);  // flushes; write errors surface through the trap
  if (s.ok() && trap.failed()) s = Error{trap.message()};
  return s;
}

// PNG has no Create() in GDAL: the image is built in a MEM dataset and copied.
Status write_png_to(const OccupancyGrid& grid, const std::string& tmp) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  GdalErrorTrap trap;
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* png = GetGDALDriverManager()->GetDriverByName("PNG");
  if (!mem || !png) return Error{"GDAL has no MEM or PNG driver"};
  GDALDataset* ds = mem->Create("", grid.width(), grid.height(), 1, GDT_Byte, nullptr);
  if (!ds) return Error{trap.message()};
  std::vector<std::uint8_t> row(static_cast<std::size_t>(grid.width()));
  Status s;
  for (int r = 0; s.ok() && r < grid.height(); ++r) {
    const int cy = grid.height() - 1 - r;
    for (int cx = 0; cx < grid.width(); ++cx) {
      row[static_cast<std::size_t>(cx)] = pgm_pixel(grid.at(cx, cy));
    }
    if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, r, grid.width(), 1, row.data(), grid.width(), 1,
                                       GDT_Byte, 0, 0, nullptr) != CE_None) {
      s = Error{trap.message()};
    }
  }
  if (s.ok()) {
    GDALDataset* out = png->CreateCopy(tmp.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
    if (!out) s = Error{trap.message()};
    if (out) GDALClose(out);
  }
  GDALClose(ds);
  if (s.ok() && trap.failed()) s = Error{trap.message()};
  return s;
}

}  // namespace

Status write_map_png(const OccupancyGrid& grid, const std::string& path) {
  if (!grid.valid() || grid.width() <= 0 || grid.height() <= 0) {
    return Error{path + ": occupancy grid is empty or its data does not match its size"};
  }
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    Status s = write_png_to(grid, tmp);
    if (!s.ok()) return Error{path + ": cannot write PNG (" + s.error() + ")"};
    return {};
  });
}

std::array<double, 6> grid_geotransform(const GridGeometry& g) {
  const double c = std::cos(g.origin.yaw), s = std::sin(g.origin.yaw), r = g.resolution;
  const double h = g.height * r;  // the top edge, in the grid frame [m]
  return {g.origin.x - s * h, c * r, s * r, g.origin.y + c * h, s * r, -c * r};
}

Status write_geotiff(const OccupancyGrid& grid, const std::string& path,
                     const ExportProvenance& provenance) {
  if (!grid.valid() || grid.width() <= 0 || grid.height() <= 0) {
    return Error{path + ": occupancy grid is empty or its data does not match its size"};
  }
  if (!(grid.resolution() > 0.0) || !std::isfinite(grid.resolution())) {
    return Error{path + ": occupancy grid resolution must be positive"};
  }
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    Status s = write_to(grid, tmp, provenance);
    if (!s.ok()) return Error{path + ": cannot write GeoTIFF (" + s.error() + ")"};
    return {};
  });
}

}  // namespace agrimap::io
