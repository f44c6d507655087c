#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <map>

#include "io/io_test_util.h"
#include "io/las_dataset.h"
#include "io/las_reader.h"

namespace agrimap::io {
namespace {

using test::shared_data;

std::map<int, std::size_t> histogram(const LasData& d) {
  std::map<int, std::size_t> h;
  for (auto c : d.classification) ++h[c];
  return h;
}

TEST(Las, SampleCFormat3WithRgb) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto d = read_las(shared_data("aerial/sample_c.las"));
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(d->header.point_format, 3);
  EXPECT_EQ(d->frame.cloud->size(), 14408u);
  auto h = histogram(*d);
  EXPECT_EQ(h[2], 1368u);
  EXPECT_EQ(h[6], 12525u);
  EXPECT_EQ(d->rgb.size(), 14408u);
  EXPECT_EQ(d->gps_time.size(), 14408u);
  // Points lie inside the header's bounds (relative to the origin, the min corner).
  for (const auto& q : *d->frame.cloud) {
    ASSERT_GE(q.x, -0.01f);
    ASSERT_LE(q.x, d->header.max.x() - d->header.min.x() + 0.01);
  }
}

TEST(Las, MvkAutzenHaystackCountsAndClasses) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto mvk = read_las(shared_data("aerial/mvk-thin.las"));
  ASSERT_TRUE(mvk.ok()) << mvk.error();
  EXPECT_EQ(mvk->header.point_format, 1);
  EXPECT_EQ(mvk->frame.cloud->size(), 6280u);
  EXPECT_EQ(histogram(*mvk)[2], 1693u);
  EXPECT_EQ(histogram(*mvk)[12], 3702u);
  auto autzen = read_las(shared_data("aerial/autzen-thin.las"));
  ASSERT_TRUE(autzen.ok()) << autzen.error();
  EXPECT_EQ(autzen->header.point_format, 3);
  EXPECT_EQ(autzen->frame.cloud->size(), 10653u);
  EXPECT_EQ(histogram(*autzen)[2], 2719u);
  EXPECT_EQ(histogram(*autzen)[1], 7934u);
  auto hay = open_dataset(shared_data("aerial/Haystack_Rock.las"));
  ASSERT_TRUE(hay.ok()) << hay.error();
  EXPECT_EQ((*hay)->format(), "las");
  pipeline::Context ctx;
  auto p = (*hay)->read("cloud", 0, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->get<PointCloudFrame>()->cloud->size(), 21932u);
  EXPECT_EQ(static_cast<LasDataset&>(**hay).header().point_format, 0);
}

TEST(Las, LazIsRefusedWithHowToConvert) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto path = shared_data("aerial/MixedConifer.laz");
  auto ds = open_dataset(path);
  ASSERT_FALSE(ds.ok());
  EXPECT_NE(ds.error().find(path), std::string::npos);
  EXPECT_NE(ds.error().find("LAZ"), std::string::npos);
  EXPECT_NE(ds.error().find("pdal translate"), std::string::npos);
  // The same bytes under a .las name are still recognised as LAZ by the header.
  const std::string dir = test::temp_dir("laz");
  auto renamed = read_las(test::write_bytes(dir + "/renamed.las", test::read_bytes(path)));
  ASSERT_FALSE(renamed.ok());
  EXPECT_NE(renamed.error().find("LAZ"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Las, TruncatedAndBitFlippedFilesGiveClearErrors) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string bytes = test::read_bytes(shared_data("aerial/sample_c.las"));
  const std::string dir = test::temp_dir("las");
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{100}, std::size_t{400}, bytes.size() / 2, bytes.size() - 1}) {
    const auto path = test::write_bytes(dir + "/cut.las", bytes.substr(0, keep));
    auto d = read_las(path);
    ASSERT_FALSE(d.ok()) << keep;
    EXPECT_NE(d.error().find(path), std::string::npos) << d.error();
  }
  // Flip every header byte in turn: each result is a value or an error, never a crash.
  for (std::size_t at = 0; at < 227; ++at) {
    std::string flipped = bytes;
    flipped[at] ^= 0xFF;
    auto d = read_las(test::write_bytes(dir + "/flip.las", flipped));
    if (d.ok()) {
      ASSERT_EQ(d->frame.cloud->size(), d->header.point_count);
    }
  }
  std::filesystem::remove_all(dir);
}

// A hand-made LAS 1.4 file in point format 7 (RGB, GPS time, extended returns/classes), laid
// out from the ASPRS R15 tables, to check the offsets of the 1.4 formats.
TEST(Las, Format7FromTheSpecificationTables) {
  std::string h(375, '\0');
  std::memcpy(&h[0], "LASF", 4);
  h[24] = 1;
  h[25] = 4;
  auto put = [](std::string& s, std::size_t at, auto v) { std::memcpy(&s[at], &v, sizeof(v)); };
  put(h, 94, std::uint16_t{375});
  put(h, 96, std::uint32_t{375});
  h[104] = 7;
  put(h, 105, std::uint16_t{36});
  put(h, 107, std::uint32_t{0});  // legacy count 0: the 64-bit count holds it
  for (int k = 0; k < 3; ++k) put(h, 131 + 8 * k, 0.01);
  for (int k = 0; k < 3; ++k) put(h, 155 + 8 * k, 1000.0);
  for (int k = 0; k < 3; ++k) put(h, 187 + 16 * k, 1000.0);  // min
  put(h, 247, std::uint64_t{1});
  std::string p(36, '\0');
  put(p, 0, std::int32_t{150});   // x = 1001.5
  put(p, 4, std::int32_t{-200});  // y = 998
  put(p, 8, std::int32_t{5});     // z = 1000.05
  put(p, 12, std::uint16_t{777});
  p[14] = static_cast<char>(2 | (3 << 4));  // return 2 of 3
  p[16] = 40;                               // class 40: only the extended formats hold it
  put(p, 22, 123456.5);
  put(p, 30, std::uint16_t{10});
  put(p, 32, std::uint16_t{20});
  put(p, 34, std::uint16_t{30});
  const std::string dir = test::temp_dir("las7");
  auto d = read_las(test::write_bytes(dir + "/f7.las", h + p));
  ASSERT_TRUE(d.ok()) << d.error();
  ASSERT_EQ(d->frame.cloud->size(), 1u);
  const auto& q = (*d->frame.cloud)[0];
  EXPECT_NEAR(q.x + d->origin.x(), 1001.5, 1e-6);
  EXPECT_NEAR(q.y + d->origin.y(), 998.0, 1e-6);
  EXPECT_NEAR(q.z + d->origin.z(), 1000.05, 1e-6);
  EXPECT_EQ(q.intensity, 777);
  EXPECT_EQ(d->return_number[0], 2);
  EXPECT_EQ(d->number_of_returns[0], 3);
  EXPECT_EQ(d->classification[0], 40);
  EXPECT_DOUBLE_EQ(d->gps_time[0], 123456.5);
  EXPECT_EQ(d->rgb[0][2], 30);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::io
