// The format selection of a run's export (`--formats`, a project's "formats", the export
// dialog): which files appear, which do not, and the messages for bad names.
#include "run/run_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "model/cloud.h"
#include "model/occupancy_grid.h"

namespace agrimap::run {
namespace {

namespace fs = std::filesystem;

pipeline::Product grid() {
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  g.resolution = 0.5;
  return pipeline::Product::make(OccupancyGrid::make(g, 0), 1);
}

pipeline::Product cloud() {
  auto points = std::make_shared<Cloud>();
  for (int i = 0; i < 3; ++i) {
    PointXYZIRT p;
    p.x = static_cast<float>(i);
    p.y = p.z = p.intensity = 0.0f;
    points->push_back(p);
  }
  PointCloudFrame frame;
  frame.cloud = points;
  frame.fields = {"x", "y", "z"};
  return pipeline::Product::make(frame, 1);
}

class RunExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("agrimap_run_export_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The files export_product() writes for `product` as `name` with `items`, or its error.
  Expected<std::vector<std::string>> write(const pipeline::Product& product,
                                           const std::string& name,
                                           const std::vector<std::string>& items) {
    pipeline::Context ctx;
    return export_product(product, name, dir_.string(), {}, ctx, items);
  }
  bool exists(const std::string& f) const { return fs::exists(dir_ / f); }

  fs::path dir_;
};

TEST_F(RunExportTest, NoItemsWriteEveryFormat) {
  auto files = write(grid(), "map", {});
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(*files, (std::vector<std::string>{"map.pgm", "map.yaml", "map.tif"}));
}

TEST_F(RunExportTest, AFormatItemWritesOnlyThatFormatOfEachProduct) {
  auto files = write(grid(), "map", {"tif", "las"});
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(*files, std::vector<std::string>{"map.tif"});
  EXPECT_FALSE(exists("map.pgm"));
  EXPECT_FALSE(exists("map.yaml"));
  files = write(cloud(), "ground", {"tif", "las"});
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(*files, std::vector<std::string>{"ground.las"});
  EXPECT_FALSE(exists("ground.pcd"));
  EXPECT_FALSE(exists("ground.ply"));
}

TEST_F(RunExportTest, ProductItemsWinOverFormatItems) {
  auto files = write(grid(), "map", {"tif", "map.pgm"});
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(*files, (std::vector<std::string>{"map.pgm", "map.yaml"}));
  EXPECT_FALSE(exists("map.tif"));
  files = write(grid(), "other", {"tif", "map.pgm"});  // not named: the FORMAT items apply
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_EQ(*files, std::vector<std::string>{"other.tif"});
}

TEST_F(RunExportTest, AProductWithNoChosenFormatIsNotWritten) {
  auto files = write(cloud(), "ground", {"tif"});
  ASSERT_TRUE(files.ok()) << files.error();
  EXPECT_TRUE(files->empty());
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(RunExportTest, AFormatTheProductLacksIsAnErrorNamingItsFormats) {
  auto files = write(grid(), "map", {"map.las"});
  ASSERT_FALSE(files.ok());
  EXPECT_EQ(files.error(),
            "product 'map' (occupancy grid) has no format 'las' (its formats: pgm, tif)");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST(CheckFormats, NamesTheValidFormatsAndExports) {
  EXPECT_TRUE(check_formats({}, {"map"}).ok());
  EXPECT_TRUE(check_formats({"tif", "map.pgm", "geojson"}, {"map"}).ok());
  EXPECT_EQ(check_formats({"tif", "tiff"}, {"map"}).error(),
            "--formats 'tiff': unknown format 'tiff' (did you mean 'tif'?) (valid: pcd, ply, las, "
            "bag, pgm, tif, tum, csv, geojson)");
  EXPECT_EQ(check_formats({"mapp.tif"}, {"map", "cloud"}).error(),
            "--formats 'mapp.tif': 'mapp' is not exported (did you mean 'map'?) (exports: map, "
            "cloud)");
  EXPECT_EQ(check_formats({".tif"}, {"map"}).error(),
            "--formats '.tif': expected FORMAT or PRODUCT.FORMAT");
}

}  // namespace
}  // namespace agrimap::run
