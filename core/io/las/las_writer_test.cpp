#include "io/las/las_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "io/io_test_util.h"
#include "test_files.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

// Points of a 100 m square near a UTM 33N coordinate, with classes, colours and times.
LasData sample(std::size_t n) {
  LasData d;
  d.origin = Eigen::Vector3d(383012.25, 5813456.5, 41.0);
  auto cloud = std::make_shared<Cloud>();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 100.f);
  for (std::size_t i = 0; i < n; ++i) {
    PointXYZIRT p;
    p.x = u(rng), p.y = u(rng), p.z = 0.03f * u(rng);
    p.intensity = static_cast<float>(i % 1000);
    p.ring = 0;
    p.time = 0.f;
    cloud->push_back(p);
    d.classification.push_back(static_cast<std::uint8_t>(i % 7 == 0 ? 64 : 2 + i % 4));
    d.rgb.push_back({static_cast<std::uint16_t>(i * 7), static_cast<std::uint16_t>(i * 13),
                     static_cast<std::uint16_t>(65535 - i)});
    d.gps_time.push_back(1.4e9 + 0.001 * static_cast<double>(i));
  }
  d.frame.cloud = cloud;
  return d;
}

const char* kWkt =
    "PROJCS[\"ETRS89 / UTM zone 33N\",GEOGCS[\"ETRS89\",DATUM[\"European_Terrestrial_Reference_"
    "System_1989\",SPHEROID[\"GRS 1980\",6378137,298.257222101]],PRIMEM[\"Greenwich\",0],UNIT["
    "\"degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"latitude_"
    "of_origin\",0],PARAMETER[\"central_meridian\",15],PARAMETER[\"scale_factor\",0.9996],"
    "PARAMETER[\"false_easting\",500000],PARAMETER[\"false_northing\",0],UNIT[\"metre\",1],"
    "AUTHORITY[\"EPSG\",\"25833\"]]";

TEST(LasWriter, RoundTripsThroughOurReader) {
  const LasData d = sample(70000);  // more than one 65536-point chunk
  const fs::path path = agrimap::test::scratch_dir("las_writer", "rt") / "a.las";
  LasWriteOptions o;
  o.wkt = kWkt;
  ASSERT_TRUE(write_las(path.string(), d, o).ok());
  auto r = read_las(path.string());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->header.version_major, 1);
  EXPECT_EQ(r->header.version_minor, 4);
  EXPECT_EQ(r->header.point_format, 7);
  EXPECT_EQ(r->header.record_length, 36);
  EXPECT_EQ(r->header.point_count, 70000u);
  EXPECT_EQ(r->header.vlr_count, 1u);
  EXPECT_EQ(r->classification, d.classification);
  EXPECT_EQ(r->rgb, d.rgb);
  EXPECT_EQ(r->gps_time, d.gps_time);
  double worst = 0;
  for (std::size_t i = 0; i < d.frame.cloud->size(); ++i) {
    const Eigen::Vector3d a = (*d.frame.cloud)[i].getVector3fMap().cast<double>() + d.origin;
    const Eigen::Vector3d b = (*r->frame.cloud)[i].getVector3fMap().cast<double>() + r->origin;
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
    ASSERT_EQ((*r->frame.cloud)[i].intensity, (*d.frame.cloud)[i].intensity);
    ASSERT_EQ(r->return_number[i], 1);
    ASSERT_EQ(r->number_of_returns[i], 1);
  }
  EXPECT_LE(worst, 0.0005 + 1e-5);  // half the 1 mm scale, plus float rounding
  // Bounds enclose the points; the WKT record follows the 375-byte header.
  EXPECT_LE(r->header.min.x(), d.origin.x() + 0.001);
  EXPECT_GE(r->header.max.x(), d.origin.x() + 99.99);
  const std::string bytes = agrimap::test::read_bytes(path);
  std::uint16_t encoding = 0, record = 0, length = 0;
  std::memcpy(&encoding, bytes.data() + 6, 2);
  EXPECT_EQ(encoding & 0x10, 0x10);
  EXPECT_EQ(bytes.substr(375 + 2, 15), "LASF_Projection");
  std::memcpy(&record, bytes.data() + 375 + 18, 2);
  std::memcpy(&length, bytes.data() + 375 + 20, 2);
  EXPECT_EQ(record, 2112);
  EXPECT_EQ(bytes.substr(375 + 54, length - 1), kWkt);
  EXPECT_EQ(bytes.size(), 375u + 54u + length + 70000u * 36u);
}

TEST(LasWriter, Format6WithoutColoursAndFormat8WithThem) {
  LasData d = sample(10);
  const fs::path dir = agrimap::test::scratch_dir("las_writer", "formats");
  for (int f : {6, 8}) {
    LasWriteOptions o;
    o.point_format = f;
    const std::string path = (dir / ("f" + std::to_string(f) + ".las")).string();
    ASSERT_TRUE(write_las(path, d, o).ok());
    auto r = read_las(path);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->header.point_format, f);
    EXPECT_EQ(r->classification, d.classification);
    if (f == 8) {
      EXPECT_EQ(r->rgb, d.rgb);
    }
  }
}

TEST(LasWriter, BadInputIsAnErrorAndLeavesTheOldFile) {
  const fs::path path = agrimap::test::scratch_dir("las_writer", "bad") / "b.las";
  LasData d = sample(20);
  ASSERT_TRUE(write_las(path.string(), d).ok());
  const std::string before = agrimap::test::read_bytes(path);
  LasData no_rgb = d;
  no_rgb.rgb.clear();
  EXPECT_EQ(write_las(path.string(), no_rgb).error(),
            path.string() + ": LAS point format 7 needs a colour per point");
  LasData short_classes = d;
  short_classes.classification.pop_back();
  EXPECT_EQ(write_las(path.string(), short_classes).error(),
            path.string() + ": 19 classes for 20 points");
  LasData far = d;
  auto cloud = std::make_shared<Cloud>(*d.frame.cloud);
  (*cloud)[3].x = 3e6f;  // beyond 2^31 mm from the offset
  far.frame.cloud = cloud;
  EXPECT_EQ(write_las(path.string(), far).error(),
            path.string() + ": point 3 lies outside the range the LAS scale can store");
  // Intensity out of what a LAS record holds: an error naming the point and the value, not a
  // clamped 65535 or 0. Values that round into 0..65535 are written rounded.
  for (const auto& [value, text] : std::vector<std::pair<float, std::string>>{
           {70000.5f, "70000.5"}, {-3.f, "-3"}, {std::nanf(""), "nan"}}) {
    LasData odd = d;
    auto c = std::make_shared<Cloud>(*d.frame.cloud);
    (*c)[7].intensity = value;
    odd.frame.cloud = c;
    EXPECT_EQ(write_las(path.string(), odd).error(),
              path.string() + ": point 7 has intensity " + text +
                  ", which a LAS intensity (an integer 0..65535) cannot hold");
  }
  EXPECT_EQ(agrimap::test::read_bytes(path), before);
  LasData edge = d;
  auto c = std::make_shared<Cloud>(*d.frame.cloud);
  (*c)[0].intensity = 65535.4f;
  (*c)[1].intensity = -0.4f;
  (*c)[2].intensity = 12.6f;
  edge.frame.cloud = c;
  const fs::path edge_path = path.parent_path() / "edge.las";
  ASSERT_TRUE(write_las(edge_path.string(), edge).ok());
  auto r = read_las(edge_path.string());
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ((*r->frame.cloud)[0].intensity, 65535.f);
  EXPECT_EQ((*r->frame.cloud)[1].intensity, 0.f);
  EXPECT_EQ((*r->frame.cloud)[2].intensity, 13.f);
  LasWriteOptions o;
  o.point_format = 3;
  EXPECT_EQ(write_las(path.string(), d, o).error(),
            path.string() + ": LAS point format 3 cannot be written (6, 7 or 8)");
  EXPECT_EQ(agrimap::test::read_bytes(path), before);
}

TEST(LasWriter, CrsFromAnEpsgCode) {
  const fs::path dir = agrimap::test::scratch_dir("las_writer", "epsg");
  LasWriteOptions o;
  o.epsg = 25833;
  ASSERT_TRUE(write_las((dir / "e.las").string(), sample(5), o).ok());
  const std::string bytes = agrimap::test::read_bytes(dir / "e.las");
  EXPECT_NE(bytes.find("UTM zone 33N"), std::string::npos);
  EXPECT_NE(bytes.find("AUTHORITY[\"EPSG\",\"25833\"]]"), std::string::npos);
  o.epsg = 1;
  EXPECT_EQ(write_las((dir / "f.las").string(), sample(5), o).error(),
            (dir / "f.las").string() + ": unknown EPSG code 1");
}

}  // namespace
}  // namespace agrimap::io
