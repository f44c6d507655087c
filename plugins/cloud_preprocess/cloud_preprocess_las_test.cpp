// Issue 22 items 1-2 through the pipeline: cloud_preprocess on the shared aerial LAS files
// keeps every LAS field on defaults, says how many points a stage removed, and its voxel
// stage does not fail on a 1.5 km tile.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <map>

#include "cloud_preprocess.h"
#include "io/dataset.h"
#include "io/export.h"
#include "io/las/las_compare_test_util.h"
#include "io/las/las_reader.h"
#include "pipeline/session.h"

namespace agrimap::preprocess {
namespace {

using io::test::read_raw_las;
using io::test::shared_data;
using pipeline::RunState;
using pipeline::Session;

struct PreprocessRun {
  std::unique_ptr<Session> session;
  std::shared_ptr<std::vector<std::string>> log = std::make_shared<std::vector<std::string>>();
  std::string las;  // the exported filtered.las
};

PreprocessRun run_on(const std::string& path, const pipeline::ParamValues& values,
                     const std::string& dir) {
  PreprocessRun r;
  auto ds = io::open_dataset(path);
  EXPECT_TRUE(ds.ok()) << ds.error();
  auto def = make_pipeline();
  auto source = io::make_frame_source(*ds, *def);
  EXPECT_TRUE(source.ok()) << source.error();
  r.session = std::make_unique<Session>(def, *source);
  r.session->context().set_log_callback(
      [log = r.log](const pipeline::LogEntry& e) { log->push_back(e.source + ": " + e.message); });
  EXPECT_TRUE(r.session->set_params(values).empty());
  const auto outcome = r.session->run();
  EXPECT_EQ(outcome.state, RunState::kDone) << outcome.error;
  std::filesystem::create_directories(dir);
  auto files = io::export_product_files(r.session->products().at("filtered"), "filtered", dir);
  EXPECT_TRUE(files.ok()) << files.error();
  r.las = dir + "/filtered.las";
  return r;
}

::testing::AssertionResult logged(const PreprocessRun& r, const std::string& text) {
  std::string all;
  for (const auto& l : *r.log) {
    if (l.find(text) != std::string::npos) return ::testing::AssertionSuccess();
    all += "\n  " + l;
  }
  return ::testing::AssertionFailure() << "'" << text << "' not in the log:" << all;
}

TEST(CloudPreprocessLas, DefaultsKeepEveryFieldCrsAndUnitOfTheSharedFiles) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = io::test::temp_dir("preprocess_las");
  for (const char* name :
       {"aerial/mvk-thin.las", "aerial/autzen-thin.las", "aerial/sample_c.las"}) {
    const std::string in = shared_data(name);
    const PreprocessRun r = run_on(in, {}, dir);
    const auto a = read_raw_las(in), b = read_raw_las(r.las);
    EXPECT_TRUE(io::test::same_las_points(a, b, io::test::identity(a.count))) << name;
    EXPECT_TRUE(io::test::same_crs_vlrs(a, b)) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.offset[k], b.offset[k]) << name;
    EXPECT_GT(io::test::las_coordinate(b, 0, 0), 600000.0) << name << ": not georeferenced";
  }
  const PreprocessRun mvk = run_on(shared_data("aerial/mvk-thin.las"), {}, dir);
  EXPECT_TRUE(logged(mvk, "is in US survey foot: coordinates converted to metres"));
  const PreprocessRun autzen = run_on(shared_data("aerial/autzen-thin.las"), {}, dir);
  EXPECT_TRUE(logged(autzen, "no CRS in the file: its coordinates are taken as metres"));
  std::filesystem::remove_all(dir);
}

TEST(CloudPreprocessLas, ACropSaysHowManyItRemovedAndKeepsTheSurvivorsFields) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = io::test::temp_dir("preprocess_crop");
  const std::string in = shared_data("aerial/mvk-thin.las");
  Roi west;  // the western 500 m of the tile (metres: the file's feet are converted)
  west.min_x = 0, west.max_x = 500, west.range_max = 1e5;
  west.min_y = west.min_z = -1e4, west.max_y = west.max_z = 1e4;
  const PreprocessRun r = run_on(in, {{"crop_enabled", true}, {"roi", west}}, dir);
  auto data = io::read_las(in);
  ASSERT_TRUE(data.ok());
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < data->frame.cloud->size(); ++i) {
    if ((*data->frame.cloud)[i].x <= 500.0f) kept.push_back(i);
  }
  ASSERT_GT(kept.size(), 1000u);
  ASSERT_LT(kept.size(), 3000u);
  const std::string removed = "removed " + std::to_string(6280 - kept.size()) + " of 6280 points";
  EXPECT_TRUE(logged(r, "crop: " + removed + " (outside the ROI"));
  const auto metrics = r.session->context().metrics();  // report.json "metrics"
  EXPECT_EQ(metrics.at("crop.points_in"), 6280.0);
  EXPECT_EQ(metrics.at("crop.points_removed"), static_cast<double>(6280 - kept.size()));
  const auto a = read_raw_las(in), b = read_raw_las(r.las);
  EXPECT_TRUE(io::test::same_las_points(a, b, kept));
  EXPECT_TRUE(io::test::same_crs_vlrs(a, b));
  std::filesystem::remove_all(dir);
}

TEST(CloudPreprocessLas, VoxelsOnAnAerialTileKeepEveryFieldOfTheirPoints) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = io::test::temp_dir("preprocess_voxel");
  const std::string in = shared_data("aerial/mvk-thin.las");  // 1.5 km x 1.5 km: 7e11 voxels
  const PreprocessRun r = run_on(in, {{"voxel_size", 0.05}}, dir);
  const auto a = read_raw_las(in), b = read_raw_las(r.las);
  ASSERT_EQ(b.count, 6280u) << "thinned points lie more than 5 cm apart";
  EXPECT_TRUE(logged(r, "voxel: kept all 6280 points"));
  // Each voxel holds one point: its centroid is that point, with every field, in voxel order.
  std::map<std::array<std::int32_t, 3>, std::size_t> by_position;
  for (std::size_t i = 0; i < a.count; ++i) {
    std::array<std::int32_t, 3> xyz;
    std::memcpy(xyz.data(), a.record(i), 12);
    by_position[xyz] = i;
  }
  std::vector<std::size_t> source;
  for (std::size_t j = 0; j < b.count; ++j) {
    std::array<std::int32_t, 3> xyz;
    std::memcpy(xyz.data(), b.record(j), 12);
    ASSERT_EQ(by_position.count(xyz), 1u) << "centroid " << j << " is no input point";
    source.push_back(by_position[xyz]);
  }
  EXPECT_TRUE(io::test::same_las_points(a, b, source));
  EXPECT_TRUE(io::test::same_crs_vlrs(a, b));
  auto hb = io::read_las_header(r.las);
  ASSERT_TRUE(hb.ok() && hb->crs);
  EXPECT_EQ(hb->crs->linear_unit, "US survey foot");
  std::filesystem::remove_all(dir);
}

TEST(CloudPreprocessLas, DroppedClassesAreGoneAndTheLogSaysHowMany) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = io::test::temp_dir("preprocess_classes");
  const std::string in = shared_data("aerial/mvk-thin.las");
  auto data = io::read_las(in);
  ASSERT_TRUE(data.ok());
  std::vector<std::size_t> kept;  // every point that is not ground (2) or water (9)
  for (std::size_t i = 0; i < data->classification.size(); ++i) {
    if (data->classification[i] != 2 && data->classification[i] != 9) kept.push_back(i);
  }
  ASSERT_GT(kept.size(), 100u);
  ASSERT_LT(kept.size(), 6000u);
  const PreprocessRun r = run_on(in, {{"drop_classes", std::string("2,9")}}, dir);
  EXPECT_TRUE(logged(r, "classes: removed " + std::to_string(6280 - kept.size()) +
                            " of 6280 points (of the classes 2,9)"));
  EXPECT_EQ(r.session->context().metrics().at("classes.points_removed"),
            static_cast<double>(6280 - kept.size()));
  const auto a = read_raw_las(in), b = read_raw_las(r.las);
  EXPECT_TRUE(io::test::same_las_points(a, b, kept)) << "every other point, every field of it";
  EXPECT_TRUE(io::test::same_crs_vlrs(a, b));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::preprocess
