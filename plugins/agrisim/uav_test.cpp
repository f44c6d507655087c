#include "uav.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "io/las/las_reader.h"
#include "test_files.h"
#include "uav_output.h"

namespace agrimap::agrisim {
namespace {

namespace fs = std::filesystem;
using agrimap::pipeline::Context;

UavConfig small(std::uint64_t seed = 1) {
  UavConfig c;
  c.area_ha = 0.02;
  c.row_length = 20.0;
  c.density = 400.0;
  c.seed = seed;
  return c;
}

fs::path write(const UavScene& s, const std::string& name) {
  const fs::path dir = agrimap::test::scratch_dir("agrisim_uav", name);
  Context ctx;
  auto files = make_uav_exportable(s)->write(dir.string(), ctx);
  EXPECT_TRUE(files.ok()) << (files.ok() ? "" : files.error());
  return dir;
}

std::string run(const std::string& cmd) {
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (p) {
    const std::size_t n = std::fread(buf, 1, sizeof(buf), p);
    if (n == 0) break;
    out.append(buf, n);
  }
  if (p) pclose(p);
  return out;
}

TEST(Uav, CloudRoundTripsThroughOurLasReader) {
  Context ctx;
  auto s = simulate_uav(small(), ctx);
  ASSERT_TRUE(s.ok()) << s.error();
  const std::size_t n = s->cloud.frame.cloud->size();
  // Nearly every ray hits: the density achieved is the one asked for.
  EXPECT_NEAR(static_cast<double>(n) / s->surveyed_area, 400.0, 8.0);
  const fs::path dir = write(*s, "rt");
  auto r = agrimap::io::read_las((dir / "uav.las").string());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->header.version_minor, 4);
  EXPECT_EQ(r->header.point_format, 7);
  ASSERT_EQ(r->frame.cloud->size(), n);
  EXPECT_EQ(r->classification, s->cloud.classification);
  EXPECT_EQ(r->rgb, s->cloud.rgb);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a =
        (*s->cloud.frame.cloud)[i].getVector3fMap().cast<double>() + s->cloud.origin;
    const Eigen::Vector3d b = (*r->frame.cloud)[i].getVector3fMap().cast<double>() + r->origin;
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.001);
  // Every class of the legend occurs.
  std::map<int, std::size_t> h;
  for (auto c : r->classification) ++h[c];
  for (int c : {2, 3, 4, 5, 64}) EXPECT_GT(h[c], 10u) << c;
  const std::string bytes = agrimap::test::read_bytes(dir / "uav.las");
  EXPECT_NE(bytes.find("UTM zone 33N"), std::string::npos);
}

TEST(Uav, PolePointsLieOnThePolesAndTheRasterMarksThem) {
  Context ctx;
  auto s = simulate_uav(small(), ctx);
  ASSERT_TRUE(s.ok()) << s.error();
  std::size_t pole_points = 0;
  for (std::size_t i = 0; i < s->cloud.classification.size(); ++i) {
    if (s->cloud.classification[i] != kLasPole) continue;
    ++pole_points;
    const Eigen::Vector2d p = (*s->cloud.frame.cloud)[i].getVector3fMap().head<2>().cast<double>() +
                              s->cloud.origin.head<2>();
    double best = 1e9;
    for (const auto& pole : s->poles) best = std::min(best, (p - pole.position.head<2>()).norm());
    EXPECT_LT(best, 0.05 + 4 * 0.02 * 1.5);  // radius plus 4 sigma of 2D noise
  }
  EXPECT_GT(pole_points, 20u);
  for (const auto& pole : s->poles) {
    EXPECT_EQ(s->labels.value_at(pole.position.head<2>()), static_cast<int>(Label::kObstacle));
  }
  // Reference lanes run midway between the pole lines of adjacent rows.
  ASSERT_EQ(s->lanes.size(), s->rows - 1);
  const std::size_t per_row = s->poles.size() / s->rows;
  for (std::size_t k = 0; k < per_row; ++k) {
    const Eigen::Vector2d a = s->poles[k].position.head<2>(),
                          b = s->poles[per_row + k].position.head<2>();
    EXPECT_NEAR((s->lanes[0][k] - a).norm(), 0.5 * s->config.row_spacing, 0.01);
    EXPECT_NEAR((s->lanes[0][k] - b).norm(), 0.5 * s->config.row_spacing, 0.01);
  }
  // The raster holds every class.
  std::map<int, std::size_t> h;
  for (auto v : s->labels.data) ++h[v];
  for (int c = 1; c <= 5; ++c) EXPECT_GT(h[c], 0u) << c;
}

TEST(Uav, GdalReadsTheRasterAndTheLanesInTheSameCrs) {
  Context ctx;
  auto s = simulate_uav(small(), ctx);
  ASSERT_TRUE(s.ok()) << s.error();
  const fs::path dir = write(*s, "gdal");
  const auto info =
      nlohmann::json::parse(run("gdalinfo -json " + (dir / "labels.tif").string()), nullptr, false);
  ASSERT_FALSE(info.is_discarded());
  EXPECT_NE(info["coordinateSystem"]["wkt"].get<std::string>().find("\"EPSG\",25833"),
            std::string::npos);
  EXPECT_EQ(info["size"][0], s->labels.width());
  const std::string lanes = run("ogrinfo -ro -al -so " + (dir / "lanes.geojson").string());
  EXPECT_NE(lanes.find("Feature Count: " + std::to_string(s->lanes.size())), std::string::npos)
      << lanes;
  EXPECT_NE(lanes.find("Line String"), std::string::npos) << lanes;
  EXPECT_NE(lanes.find("UTM zone 33N"), std::string::npos) << lanes;
  std::ifstream csv(dir / "poles.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "id,row,easting,northing,elevation,height");
}

TEST(Uav, SameSeedSameBytes) {
  Context ctx;
  auto a = simulate_uav(small(3), ctx), b = simulate_uav(small(3), ctx),
       c = simulate_uav(small(4), ctx);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  const fs::path da = write(*a, "a"), db = write(*b, "b"), dc = write(*c, "c");
  using agrimap::test::read_bytes;
  for (const char* f : {"uav.las", "poles.csv", "labels.tif", "lanes.geojson", "scene.json"}) {
    EXPECT_EQ(read_bytes(da / f), read_bytes(db / f)) << f;
  }
  EXPECT_NE(read_bytes(da / "uav.las"), read_bytes(dc / "uav.las"));
}

TEST(Uav, BadCropIsAnError) {
  Context ctx;
  UavConfig c = small();
  c.crop = "pear";
  EXPECT_EQ(simulate_uav(c, ctx).error(), "crop 'pear' is not one of berry, apple");
}

}  // namespace
}  // namespace agrimap::agrisim
