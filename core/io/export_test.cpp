#include "io/export.h"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/cloud/cloud_io.h"
#include "io/geo/geojson.h"
#include "io/grid/geotiff_writer.h"
#include "io/grid/grid_map_io.h"
#include "io/io_test_util.h"
#include "io/las/las_reader.h"
#include "model/cloud.h"
#include "model/occupancy_grid.h"
#include "model/trajectory.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

// 4 x 3 grid: every class of value, a distinct top row so the flip shows.
OccupancyGrid sample_grid() {
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  g.resolution = 0.5;
  g.origin = {10.0, -2.0, 0.0};
  OccupancyGrid grid = OccupancyGrid::make(g);
  const std::int8_t values[12] = {0, 100, -1, 50, 10, 70, 19, 20, 100, 100, 0, -1};
  grid.data.assign(values, values + 12);
  return grid;
}

// "key: value" lines of a flat YAML map; comments skipped.
std::map<std::string, std::string> parse_flat_yaml(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    EXPECT_NE(colon, std::string::npos) << line;
    if (colon != std::string::npos) kv[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return kv;
}

pipeline::Product grid_product(const OccupancyGrid& g) { return pipeline::Product::make(g, 7); }

TEST(Export, OccupancyGridWritesPgmYamlAndGeoTiff) {
  const std::string dir = test::temp_dir("export_grid");
  ExportProvenance prov{"9.9.9", "test_pipeline@2", "{\n \"a\": 1\n}", {{"in.bag", "xxh3:ab"}}};
  auto files = export_product_files(grid_product(sample_grid()), "map", dir, prov);
  ASSERT_TRUE(files.ok()) << files.error();
  ASSERT_EQ(files->size(), 3u);
  EXPECT_EQ(fs::path((*files)[0]).filename(), "map.pgm");
  EXPECT_EQ(fs::path((*files)[1]).filename(), "map.yaml");
  EXPECT_EQ(fs::path((*files)[2]).filename(), "map.tif");
  const std::string yaml = test::read_bytes((*files)[1]);
  const auto kv = parse_flat_yaml(yaml);
  EXPECT_EQ(kv.at("image"), "map.pgm");
  EXPECT_EQ(kv.at("resolution"), "0.5");
  EXPECT_EQ(kv.at("origin"), "[10, -2, 0]");
  EXPECT_EQ(kv.at("negate"), "0");
  EXPECT_EQ(kv.at("occupied_thresh"), "0.65");
  EXPECT_EQ(kv.at("free_thresh"), "0.196");
  EXPECT_EQ(kv.at("mode"), "trinary");
  EXPECT_NE(yaml.find("# pipeline: test_pipeline@2\n"), std::string::npos);
  EXPECT_NE(yaml.find("# parameters: {  \"a\": 1 }\n"), std::string::npos);
  EXPECT_NE(yaml.find("# input: in.bag=xxh3:ab\n"), std::string::npos);
  // The one-path wrapper writes the same files (without provenance) and returns the PGM.
  auto single = export_product(grid_product(sample_grid()), "map", dir);
  ASSERT_TRUE(single.ok()) << single.error();
  EXPECT_EQ(*single, (*files)[0]);
  EXPECT_EQ(test::read_bytes((*files)[0]), test::read_bytes(*single));
}

TEST(Export, PgmRoundTripGivesNav2Values) {
  const std::string dir = test::temp_dir("export_pgm");
  const OccupancyGrid grid = sample_grid();
  auto files = write_nav2_map(grid, dir + "/m");
  ASSERT_TRUE(files.ok()) << files.error();
  auto img = read_pgm((*files)[0]);
  ASSERT_TRUE(img.ok()) << img.error();
  ASSERT_EQ(img->width, 4);
  ASSERT_EQ(img->height, 3);
  // What Nav2 reads back: <= 19 free, >= 65 occupied, the rest unknown.
  const std::int8_t expect[12] = {0, 100, -1, -1, 0, 100, 0, -1, 100, 100, 0, -1};
  for (int cy = 0; cy < 3; ++cy) {
    for (int cx = 0; cx < 4; ++cx) {
      const std::size_t px = static_cast<std::size_t>((2 - cy) * 4 + cx);  // top row = max y
      EXPECT_EQ(nav2_occupancy(img->pixels[px]), expect[cy * 4 + cx]) << cx << "," << cy;
    }
  }
  EXPECT_EQ(img->pixels[0], kPgmOccupied);  // cell (0, 2) = 100, the image's top-left
  EXPECT_EQ(img->pixels[8], kPgmFree);      // cell (0, 0) = 0, the bottom-left
  EXPECT_EQ(img->pixels[10], kPgmUnknown);  // cell (2, 0) = -1
  EXPECT_FALSE(read_pgm(test::write_bytes(dir + "/bad.pgm", "P5\n4 3\n255\nabc")).ok());
  EXPECT_FALSE(read_pgm(test::write_bytes(dir + "/bad2.pgm", "P2\n")).ok());
}

struct GdalFile {
  explicit GdalFile(const std::string& path) {
    GDALAllRegister();
    ds = static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly));
  }
  ~GdalFile() {
    if (ds) GDALClose(ds);
  }
  GDALDataset* ds = nullptr;
};

TEST(Export, GeoTiffReopensWithTransformNodataAndEpsg25833) {
  const std::string dir = test::temp_dir("export_tif");
  OccupancyGrid grid = sample_grid();
  grid.geometry.origin = {389000.0, 5819000.0, 0.0};  // UTM 33N, around Berlin
  grid.geo = GeoReference{"", 25833};
  const std::string path = dir + "/g.tif";
  ASSERT_TRUE(write_geotiff(grid, path, {"", "p@1", "{}", {}}).ok());
  GdalFile f(path);
  ASSERT_NE(f.ds, nullptr);
  EXPECT_EQ(f.ds->GetRasterXSize(), 4);
  EXPECT_EQ(f.ds->GetRasterYSize(), 3);
  double gt[6];
  ASSERT_EQ(f.ds->GetGeoTransform(gt), CE_None);
  const double want[6] = {389000.0, 0.5, 0.0, 5819001.5, 0.0, -0.5};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(gt[i], want[i]) << i;
  const OGRSpatialReference* srs = f.ds->GetSpatialRef();
  ASSERT_NE(srs, nullptr);
  ASSERT_NE(srs->GetAuthorityCode(nullptr), nullptr);
  EXPECT_STREQ(srs->GetAuthorityCode(nullptr), "25833");
  GDALRasterBand* band = f.ds->GetRasterBand(1);
  EXPECT_EQ(band->GetRasterDataType(), GDT_Byte);
  int has_nodata = 0;
  EXPECT_DOUBLE_EQ(band->GetNoDataValue(&has_nodata), 255.0);
  EXPECT_TRUE(has_nodata);
  std::uint8_t px[12];
  ASSERT_EQ(band->RasterIO(GF_Read, 0, 0, 4, 3, px, 4, 3, GDT_Byte, 0, 0, nullptr), CE_None);
  EXPECT_EQ(px[0], 100);  // top-left = cell (0, 2)
  EXPECT_EQ(px[3], 255);  // cell (3, 2) unknown
  EXPECT_EQ(px[8], 0);    // bottom-left = cell (0, 0)
  EXPECT_EQ(px[11], 50);  // cell (3, 0)
  EXPECT_STREQ(f.ds->GetMetadataItem("AGRIMAP_PIPELINE"), "p@1");
  EXPECT_NE(f.ds->GetMetadataItem("AGRIMAP_VERSION"), nullptr);
  EXPECT_EQ(f.ds->GetMetadataItem("AGRIMAP_CRS_NOTE"), nullptr);
}

TEST(Export, MapPngHasThePgmPixelsTopRowFirst) {
  const std::string dir = test::temp_dir("export_png");
  const std::string path = dir + "/m.png";
  ASSERT_TRUE(write_map_png(sample_grid(), path).ok());
  GdalFile f(path);
  ASSERT_NE(f.ds, nullptr);
  EXPECT_STREQ(f.ds->GetDriver()->GetDescription(), "PNG");
  ASSERT_EQ(f.ds->GetRasterXSize(), 4);
  ASSERT_EQ(f.ds->GetRasterYSize(), 3);
  std::uint8_t px[12];
  ASSERT_EQ(
      f.ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, 4, 3, px, 4, 3, GDT_Byte, 0, 0, nullptr),
      CE_None);
  EXPECT_EQ(px[0], kPgmOccupied);  // top-left = cell (0, 2), 100 %
  EXPECT_EQ(px[3], kPgmUnknown);   // cell (3, 2) unknown
  EXPECT_EQ(px[8], kPgmFree);      // bottom-left = cell (0, 0), 0 %
  EXPECT_FALSE(write_map_png(OccupancyGrid{}, dir + "/empty.png").ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/empty.png"));
}

TEST(Export, GeoTiffWithoutGeoreferenceGetsLocalCsAndRotatedTransform) {
  const std::string dir = test::temp_dir("export_tif_local");
  OccupancyGrid grid = sample_grid();
  grid.geometry.origin = {1.0, 2.0, M_PI / 2};
  const std::string path = dir + "/l.tif";
  ASSERT_TRUE(write_geotiff(grid, path).ok());
  GdalFile f(path);
  ASSERT_NE(f.ds, nullptr);
  double gt[6];
  ASSERT_EQ(f.ds->GetGeoTransform(gt), CE_None);
  // Pixel (0, 0) corner = grid point (0, 1.5 m) rotated by 90 deg: (1 - 1.5, 2).
  EXPECT_NEAR(gt[0], -0.5, 1e-12);
  EXPECT_NEAR(gt[3], 2.0, 1e-12);
  EXPECT_NEAR(gt[1], 0.0, 1e-12);
  EXPECT_NEAR(gt[4], 0.5, 1e-12);
  const OGRSpatialReference* srs = f.ds->GetSpatialRef();
  ASSERT_NE(srs, nullptr);
  EXPECT_TRUE(srs->IsLocal());
  EXPECT_NE(f.ds->GetMetadataItem("AGRIMAP_CRS_NOTE"), nullptr);
}

TEST(Export, FailedWriteLeavesTheOldFiles) {
  const std::string dir = test::temp_dir("export_fail");
  ASSERT_TRUE(export_product_files(grid_product(sample_grid()), "m", dir).ok());
  const std::string old_tif = test::read_bytes(dir + "/m.tif");
  const std::string old_pgm = test::read_bytes(dir + "/m.pgm");
  // A directory where the temporary files go makes both writers fail mid-way.
  const std::string pid = std::to_string(::getpid());
  fs::create_directories(dir + "/.m.tif.tmp" + pid + "/x");
  fs::create_directories(dir + "/.m.pgm.tmp" + pid + "/x");
  OccupancyGrid other = sample_grid();
  other.data.assign(12, 0);
  auto tif = write_geotiff(other, dir + "/m.tif");
  EXPECT_FALSE(tif.ok());
  if (!tif.ok()) {
    EXPECT_NE(tif.error().find("m.tif"), std::string::npos) << tif.error();
  }
  EXPECT_EQ(test::read_bytes(dir + "/m.tif"), old_tif);
  EXPECT_FALSE(export_product_files(grid_product(other), "m", dir).ok());
  EXPECT_EQ(test::read_bytes(dir + "/m.pgm"), old_pgm);
  OccupancyGrid broken = sample_grid();
  broken.data.pop_back();
  EXPECT_FALSE(export_product_files(grid_product(broken), "b", dir).ok());
  EXPECT_FALSE(fs::exists(dir + "/b.pgm"));
  fs::remove_all(dir);
}

TEST(Export, TrajectoryWritesTumAndCsv) {
  const std::string dir = test::temp_dir("export_traj");
  Trajectory t;
  t.poses.push_back(Pose3::from(1.5, {1, 2, 3}, Eigen::Quaterniond::Identity()));
  t.poses.push_back(Pose3::from(
      2.25, {4, 5, 6}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))));
  auto files = export_product_files(pipeline::Product::make(t, 3), "traj", dir, {"", "p@1"});
  ASSERT_TRUE(files.ok()) << files.error();
  ASSERT_EQ(files->size(), 3u);
  auto back = read_tum((*files)[0]);
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_DOUBLE_EQ(back->poses[1].stamp, 2.25);
  EXPECT_NEAR(to_pose2(back->poses[1].T_world_body).yaw, 0.5, 1e-12);
  EXPECT_NE(test::read_bytes((*files)[0]).find("# pipeline: p@1\n"), std::string::npos);
  const std::string csv = test::read_bytes((*files)[1]);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "stamp,x,y,z,qx,qy,qz,qw,yaw");
  EXPECT_NE(csv.find("\n1.5,1,2,3,0,0,0,1,0\n"), std::string::npos) << csv;
  auto path = read_geojson_parts((*files)[2], "line");
  ASSERT_TRUE(path.ok()) << path.error();
  ASSERT_EQ(path->size(), 1u);
  ASSERT_EQ((*path)[0].size(), 2u);
  EXPECT_EQ((*path)[0][1], Eigen::Vector2d(4, 5));
  EXPECT_FALSE(export_product_files(pipeline::Product::make(42, 1), "n", dir).ok());
}

TEST(Export, PointCloudWritesPcdPlyAndLasThatReadBack) {
  const std::string dir = test::temp_dir("export_cloud");
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 5; ++i) {
    PointXYZIRT p;
    p.x = 0.5f * static_cast<float>(i);
    p.y = -1.0f;
    p.z = 2.0f + static_cast<float>(i);
    p.intensity = 10.0f * static_cast<float>(i);
    cloud->push_back(p);
  }
  PointCloudFrame frame;
  frame.cloud = cloud;
  frame.fields = {"x", "y", "z", "intensity"};
  auto files = export_product_files(pipeline::Product::make(frame, 1), "cloud", dir);
  ASSERT_TRUE(files.ok()) << files.error();
  ASSERT_EQ(files->size(), 3u);
  EXPECT_EQ(fs::path((*files)[0]).extension(), ".pcd");
  EXPECT_EQ(fs::path((*files)[1]).extension(), ".ply");
  EXPECT_EQ(fs::path((*files)[2]).extension(), ".las");
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& f = (*files)[i];
    auto back = read_cloud_file(f);
    ASSERT_TRUE(back.ok()) << back.error();
    ASSERT_EQ(back->cloud->size(), 5u) << f;
    EXPECT_FLOAT_EQ(back->cloud->points[4].x, 2.0f) << f;
    EXPECT_FLOAT_EQ(back->cloud->points[4].z, 6.0f) << f;
  }
  // The LAS copy: the same points within the 1 mm scale, intensities kept, no CRS.
  auto las = read_las((*files)[2]);
  ASSERT_TRUE(las.ok()) << las.error();
  ASSERT_EQ(las->frame.cloud->size(), 5u);
  const auto& p4 = las->frame.cloud->points[4];
  EXPECT_NEAR(p4.x + las->origin.x(), 2.0, 1e-3);
  EXPECT_NEAR(p4.y + las->origin.y(), -1.0, 1e-3);
  EXPECT_NEAR(p4.z + las->origin.z(), 6.0, 1e-3);
  EXPECT_FLOAT_EQ(p4.intensity, 40.0f);
  EXPECT_FALSE(las->header.crs.has_value());
  EXPECT_EQ(test::read_bytes((*files)[1]).rfind("ply\n", 0), 0u);
  EXPECT_EQ(las->header.point_format, 6);
}

TEST(Export, ColouredCloudGoesToLasFormat7WithFullScaleColour) {
  const std::string dir = test::temp_dir("export_rgb");
  auto cloud = std::make_shared<Cloud>();
  PointCloudFrame frame;
  for (int i = 0; i < 3; ++i) {
    PointXYZIRT p;
    p.x = static_cast<float>(i);
    p.y = p.z = p.intensity = p.time = 0.0f;
    p.ring = 0;
    cloud->push_back(p);
  }
  frame.cloud = cloud;
  frame.rgb = {{255, 0, 1}, {12, 200, 128}, {0, 0, 0}};
  auto files = export_product_files(pipeline::Product::make(frame, 1), "coloured", dir);
  ASSERT_TRUE(files.ok()) << files.error();
  auto las = read_las((*files)[2]);
  ASSERT_TRUE(las.ok()) << las.error();
  EXPECT_EQ(las->header.point_format, 7);
  ASSERT_EQ(las->rgb.size(), 3u);
  EXPECT_EQ(las->rgb[0][0], 65535);  // 255 * 257
  EXPECT_EQ(las->rgb[0][2], 257);
  EXPECT_EQ(las->rgb[1][1], 200 * 257);
  EXPECT_FALSE(las->rgb_8bit);
  ASSERT_TRUE(las->frame.has_rgb());
  EXPECT_EQ(las->frame.rgb[1], (std::array<std::uint8_t, 3>{12, 200, 128}));
  // PCD and PLY keep the colour too, next to the other fields.
  for (std::size_t i = 0; i < 2; ++i) {
    auto back = read_cloud_file((*files)[i]);
    ASSERT_TRUE(back.ok()) << back.error();
    ASSERT_TRUE(back->has_rgb()) << (*files)[i];
    EXPECT_EQ(back->rgb[0], (std::array<std::uint8_t, 3>{255, 0, 1})) << (*files)[i];
    EXPECT_EQ(back->rgb[1], (std::array<std::uint8_t, 3>{12, 200, 128})) << (*files)[i];
    EXPECT_FLOAT_EQ(back->cloud->points[2].x, 2.0f) << (*files)[i];
  }
}

}  // namespace
}  // namespace agrimap::io
