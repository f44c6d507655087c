#include "io/grid/geotiff_reader.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "io/grid/geotiff_writer.h"

namespace agrimap::io {
namespace {

// GDAL's messages go to CPLGetLastErrorMsg() instead of stderr while this lives.
struct QuietGdal {
  QuietGdal() {
    CPLErrorReset();
    CPLPushErrorHandler(CPLQuietErrorHandler);
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
  static std::string last() {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? m : "unknown GDAL error";
  }
};

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};

bool is_integer_type(GDALDataType t) {
  switch (t) {
    case GDT_Byte:
    case GDT_UInt16:
    case GDT_Int16:
    case GDT_UInt32:
    case GDT_Int32:
      return true;
    default:
      return false;
  }
}

std::optional<GeoReference> read_crs(GDALDataset* ds) {
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (!srs || srs->IsLocal()) return std::nullopt;
  GeoReference geo;
  char* wkt = nullptr;
  if (srs->exportToWkt(&wkt) == OGRERR_NONE && wkt) geo.wkt = wkt;
  CPLFree(wkt);
  const char* code = srs->GetAuthorityCode(nullptr);
  const char* name = srs->GetAuthorityName(nullptr);
  if (code && name && std::string(name) == "EPSG") geo.epsg = std::atoi(code);
  return geo;
}

}  // namespace

Expected<GridGeometry> geometry_from_geotransform(const std::array<double, 6>& gt, int width,
                                                  int height) {
  for (double v : gt) {
    if (!std::isfinite(v)) return Error{"the geotransform is not finite"};
  }
  // grid_geotransform(): gt = {x0 - s h, c r, s r, y0 + c h, s r, -c r}.
  const double r = std::hypot(gt[1], gt[4]);
  if (!(r > 0.0)) return Error{"the geotransform has a zero pixel size"};
  const double c = gt[1] / r, s = gt[4] / r;
  const double tol = 1e-9 * r;
  if (std::abs(gt[2] - s * r) > tol || std::abs(gt[5] + c * r) > tol) {
    return Error{"the geotransform is sheared, mirrored or has non-square pixels"};
  }
  GridGeometry g;
  g.width = width;
  g.height = height;
  g.resolution = r;
  g.origin.yaw = std::atan2(s, c);
  const double h = height * r;
  g.origin.x = gt[0] + s * h;
  g.origin.y = gt[3] - c * h;
  return g;
}

Expected<ByteRaster> read_byte_raster(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  QuietGdal quiet;
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) return Error{path + ": cannot open as a raster (" + QuietGdal::last() + ")"};
  if (ds->GetRasterCount() < 1) return Error{path + ": the raster has no band"};
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (!is_integer_type(band->GetRasterDataType())) {
    return Error{path + ": band 1 is " +
                 std::string(GDALGetDataTypeName(band->GetRasterDataType())) +
                 ", expected integer values 0..255"};
  }
  std::array<double, 6> gt{};
  if (ds->GetGeoTransform(gt.data()) != CE_None) {
    return Error{path + ": the raster has no geotransform"};
  }
  const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
  auto geometry = geometry_from_geotransform(gt, w, h);
  if (!geometry.ok()) return Error{path + ": " + geometry.error()};
  ByteRaster out;
  out.geometry = *geometry;
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  if (has_nodata) out.nodata = static_cast<int>(nodata);
  out.geo = read_crs(ds.get());
  out.values.resize(out.geometry.cell_count());
  std::vector<std::int32_t> row(static_cast<std::size_t>(w));
  for (int r = 0; r < h; ++r) {
    if (band->RasterIO(GF_Read, 0, r, w, 1, row.data(), w, 1, GDT_Int32, 0, 0, nullptr) !=
        CE_None) {
      return Error{path + ": cannot read row " + std::to_string(r) + " (" + QuietGdal::last() +
                   ")"};
    }
    const int cy = h - 1 - r;
    for (int cx = 0; cx < w; ++cx) {
      const std::int32_t v = row[static_cast<std::size_t>(cx)];
      if (v < 0 || v > 255) {
        return Error{path + ": value " + std::to_string(v) + " at pixel (" + std::to_string(cx) +
                     ", " + std::to_string(r) + ") is outside 0..255"};
      }
      out.values[out.geometry.index(cx, cy)] = static_cast<std::uint8_t>(v);
    }
  }
  return out;
}

Expected<OccupancyGrid> read_geotiff_grid(const std::string& path) {
  auto raster = read_byte_raster(path);
  if (!raster.ok()) return Error{raster.error()};
  const int nodata = raster->nodata.value_or(kGeoTiffNoData);
  OccupancyGrid grid = OccupancyGrid::make(raster->geometry);
  grid.geo = raster->geo;
  for (std::size_t i = 0; i < raster->values.size(); ++i) {
    const int v = raster->values[i];
    if (v == nodata) continue;  // unknown
    if (v > 100) {
      return Error{path + ": value " + std::to_string(v) +
                   " is not an occupancy in 0..100 % (nor the nodata value " +
                   std::to_string(nodata) + ")"};
    }
    grid.data[i] = static_cast<std::int8_t>(v);
  }
  return grid;
}

}  // namespace agrimap::io
