#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>

#include "io/io_test_util.h"
#include "io/laser_logs/breezyslam_dat.h"
#include "io/laser_logs/carmen_log.h"
#include "io/laser_logs/laser_log_dataset.h"

namespace agrimap::io {
namespace {

using test::shared_data;
constexpr double kPi = 3.14159265358979323846;

struct CarmenCase {
  const char* file;
  std::size_t scans, beams;
  double increment_deg;
};

class CarmenLogs : public ::testing::TestWithParam<CarmenCase> {};

TEST_P(CarmenLogs, CountsAndBeamGeometryMatchTheReadme) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto& c = GetParam();
  auto ds = open_dataset(shared_data(std::string("laser2d/carmen/") + c.file));
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_EQ((*ds)->format(), "carmen");
  const auto streams = (*ds)->streams();
  ASSERT_GE(streams.size(), 2u);
  EXPECT_EQ(streams[0].name, "scan");
  EXPECT_EQ(streams[0].type, "LaserScan");
  EXPECT_EQ(streams[0].count, c.scans);
  EXPECT_EQ(streams[1].name, "reference_pose");
  EXPECT_EQ(streams[1].count, c.scans);
  pipeline::Context ctx;
  for (std::size_t i : {std::size_t{0}, c.scans - 1}) {
    auto p = (*ds)->read("scan", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* scan = p->get<LaserScan>();
    ASSERT_NE(scan, nullptr);
    EXPECT_EQ(scan->size(), c.beams);
    EXPECT_NEAR(scan->angle_min, -kPi / 2, 1e-12);
    EXPECT_NEAR(scan->angle_increment, c.increment_deg * kPi / 180, 1e-12);
    EXPECT_LE(scan->angle_max(), kPi / 2 + 1e-9);
  }
  auto pose = (*ds)->read("reference_pose", 0, ctx);
  ASSERT_TRUE(pose.ok()) << pose.error();
  ASSERT_NE(pose->get<StampedPose2>(), nullptr);
}

INSTANTIATE_TEST_SUITE_P(Readme, CarmenLogs,
                         ::testing::Values(CarmenCase{"intel-corrected.log.gz", 910, 180, 1.0},
                                           CarmenCase{"freiburg-campus-corrected.log.gz", 2008, 360,
                                                      0.5},
                                           CarmenCase{"csail-corrected.log.gz", 406, 361, 0.5}));

TEST(CarmenLog, IntelSpotValuesAndOdometry) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto log = read_carmen_log(shared_data("laser2d/carmen/intel-corrected.log.gz"));
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_FALSE(log->synthetic_stamps);
  // First FLASER line: pose 0.600266 -0.0320327 -0.354665, ipc_timestamp 32.9068.
  EXPECT_DOUBLE_EQ(log->reference[0].pose.x, 0.600266);
  EXPECT_DOUBLE_EQ(log->reference[0].pose.yaw, -0.354665);
  EXPECT_DOUBLE_EQ(log->scans[0].stamp, 32.9068);
  EXPECT_DOUBLE_EQ(log->scans.back().stamp, 2683.77);
  EXPECT_EQ(log->odometry.size(), 14541u);  // ODOM lines are not all zeros
  EXPECT_TRUE(log->warnings.empty());
}

TEST(CarmenLog, FreiburgZeroStampsBecomeLineNumbers) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto log = read_carmen_log(shared_data("laser2d/carmen/freiburg-campus-corrected.log.gz"));
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_TRUE(log->synthetic_stamps);
  for (std::size_t i = 1; i < log->scans.size(); ++i) {
    ASSERT_GT(log->scans[i].stamp, log->scans[i - 1].stamp);
  }
}

// A gzip'ed copy of `bytes` in the temp dir.
std::string gzip_to(const std::string& path, const std::string& bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size()));
  gzclose(f);
  return path;
}

TEST(CarmenLog, TruncatedBitFlippedAndEmptyLogsGiveErrorsOrWarnings) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string gz = test::read_bytes(shared_data("laser2d/carmen/intel-corrected.log.gz"));
  const std::string dir = test::temp_dir("carmen");
  // Truncated gzip: the scans before the cut are kept, with a warning.
  auto cut = open_dataset(test::write_bytes(dir + "/cut.log.gz", gz.substr(0, gz.size() / 2)));
  ASSERT_TRUE(cut.ok()) << cut.error();
  EXPECT_GT((*cut)->streams()[0].count, 100u);
  EXPECT_LT((*cut)->streams()[0].count, 910u);
  pipeline::Context ctx;
  ASSERT_TRUE((*cut)->read("scan", 0, ctx).ok());
  ASSERT_FALSE(ctx.warnings().empty());
  EXPECT_NE(ctx.warnings()[0].message.find("cut.log.gz"), std::string::npos);
  // Bit flips in the compressed stream: an error naming the file, or scans plus a warning.
  std::string flipped = gz;
  for (std::size_t at = 1000; at < gz.size(); at += 50000) flipped[at] ^= 0x10;
  const auto fpath = test::write_bytes(dir + "/flipped.log.gz", flipped);
  auto f = read_carmen_log(fpath);
  if (f.ok()) {
    EXPECT_FALSE(f->warnings.empty());
  } else {
    EXPECT_NE(f.error().find(fpath), std::string::npos);
  }
  // Damaged text lines inside a valid gzip stream are skipped and counted.
  const std::string text =
      "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1.0 host 1.0\n"
      "FLASER 3 1.0 2.x 3.0 0 0 0 0 0 0 1.1 host 1.1\n"
      "FLASER 99999999 1.0\n"
      "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1.2 host 1.2\n";
  auto damaged = read_carmen_log(gzip_to(dir + "/damaged.log.gz", text));
  ASSERT_TRUE(damaged.ok()) << damaged.error();
  EXPECT_EQ(damaged->scans.size(), 2u);
  ASSERT_EQ(damaged->warnings.size(), 1u);
  EXPECT_NE(damaged->warnings[0].find("skipped 2"), std::string::npos);
  EXPECT_TRUE(damaged->odometry.empty());
  // No scan at all, and no file at all.
  auto empty = open_dataset(test::write_bytes(dir + "/empty.log", "ODOM 0 0 0 0 0 0 1 h 1\n"));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().find("empty.log"), std::string::npos);
  EXPECT_FALSE(open_dataset(dir + "/missing.log").ok());
  std::filesystem::remove_all(dir);
}

TEST(BreezySlam, Exp1Has756ScansOf682BeamsAndTickOdometry) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("laser2d/breezyslam/exp1.dat"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_EQ((*ds)->format(), "breezyslam");
  const auto streams = (*ds)->streams();
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].count, 756u);
  EXPECT_EQ(streams[1].type, "Odometry");
  EXPECT_EQ(streams[1].count, 756u);
  EXPECT_NEAR(streams[0].last_stamp - streams[0].first_stamp, 74.6, 0.05);
  EXPECT_NEAR((streams[0].count - 1) / (streams[0].last_stamp - streams[0].first_stamp), 10.0, 0.2);
  pipeline::Context ctx;
  auto p = (*ds)->read("scan", 0, ctx);
  ASSERT_TRUE(p.ok()) << p.error();
  const auto* scan = p->get<LaserScan>();
  ASSERT_EQ(scan->size(), 682u);
  EXPECT_NEAR(scan->angle_max() - scan->angle_min, 240.0 * kPi / 180, 1e-9);
  EXPECT_TRUE(std::isnan(scan->ranges[0]));  // raw 0 mm < 70 mm: invalid
  EXPECT_NEAR(scan->stamp, 212.387282, 1e-9);
  // The rover drives: the integrated odometry moves, and by a plausible amount.
  auto last = (*ds)->read("odom", 755, ctx);
  ASSERT_TRUE(last.ok());
  const double travelled = last->get<Odometry>()->position.head<2>().norm();
  EXPECT_GT(travelled, 1.0);
  EXPECT_LT(travelled, 74.6 * 2.0);  // under 2 m/s on average
}

TEST(BreezySlam, ShortAndJunkLinesAreSkipped) {
  const std::string dir = test::temp_dir("breezy");
  std::string good = "1000000 0 10 20";
  for (int i = 4; i < 24 + 682; ++i) good += " 500";
  const auto path =
      test::write_bytes(dir + "/x.dat", good + "\n1 2 3\n" + good + " junk\n\n" + good + "\n");
  auto log = read_breezyslam_dat(path);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 2u);
  EXPECT_FLOAT_EQ(log->scans[0].ranges[5], 0.5f);
  ASSERT_EQ(log->warnings.size(), 1u);
  EXPECT_FALSE(read_breezyslam_dat(test::write_bytes(dir + "/bad.dat", "nonsense\n")).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::io
