// The memory check before a reader allocates: its message, what /proc/meminfo gives, and the
// LAS reader's estimate against what it really holds.
#include "io/memory_budget.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/io_test_util.h"
#include "io/las/las_reader.h"

namespace agrimap::io {
namespace {

TEST(MemoryBudget, AFileThatDoesNotFitIsRefusedWithItsFigures) {
  const auto s = check_memory("/data/field.las", 2'000'000'000, 180'000'000'000, 20'500'000'000);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(),
            "/data/field.las: its 2,000,000,000 points need about 180.0 GB in memory and 20.5 GB "
            "is available: agrimap holds a cloud in memory whole (reading it in tiles is not "
            "built yet); split or thin the file first, or close other programs");
  EXPECT_TRUE(check_memory("a.las", 10, 1000, 1000).ok());          // just fits
  EXPECT_TRUE(check_memory("a.las", 10, 1000, std::nullopt).ok());  // unknown: not refused
}

TEST(MemoryBudget, AvailableMemoryIsBetweenZeroAndRamPlusSwap) {
  std::uint64_t total = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    std::uint64_t kb = 0;
    if ((key == "MemTotal:" || key == "SwapTotal:") && meminfo >> kb) total += kb * 1024;
  }
  const auto available = available_memory();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 0u);
  EXPECT_LE(*available, total);
}

// The estimate is what read_las holds per point, to the byte, on a file with colour and GPS
// time (format 3); a header promising 10^11 such points is refused on any machine of today.
TEST(MemoryBudget, LasEstimateIsWhatTheReaderHolds) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string path = test::shared_data("aerial/sample_c.las");
  auto d = read_las(path);
  ASSERT_TRUE(d.ok()) << d.error();
  const std::size_t n = d->frame.cloud->size();
  const std::uint64_t held =
      d->frame.records->bytes.size() + n * sizeof(Cloud::PointType) + d->frame.labels.size() +
      d->frame.rgb.size() * 3 + d->classification.size() + d->return_number.size() +
      d->number_of_returns.size() + d->rgb.size() * 6 + d->gps_time.size() * 8;
  EXPECT_EQ(las_memory_needed(d->header), held);
  LasHeader huge = d->header;
  huge.point_count = 100'000'000'000;
  const auto s = check_memory(path, huge.point_count, las_memory_needed(huge), available_memory());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("100,000,000,000 points need about"), std::string::npos) << s.error();
}

}  // namespace
}  // namespace agrimap::io
