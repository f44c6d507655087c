// `agrimap-cli run --formats` and a project's "formats": only the chosen files are written,
// a bad name is refused before the run, and --save-project keeps the choice.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"

#include <filesystem>

namespace {

namespace fs = std::filesystem;
using agrimap::test::kData;
using agrimap::test::run_cli;

const std::string kCloud = kData + "/cloud3d/pcl/cturtle.pcd";

// The product files in `dir` (report.json and projects left out), sorted.
std::vector<std::string> products_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f != "report.json" && f.find(".agrimap.json") == std::string::npos) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CliFormats, WritesOnlyTheChosenFormats) {
  if (!fs::exists(kCloud)) GTEST_SKIP() << "../shared/data absent";
  const fs::path out = agrimap::test::cli_scratch("formats");
  const std::string run =
      "run --pipeline cloud_preprocess --set voxel_size=0.01 -q --input " + kCloud + " --out ";
  auto r = run_cli(run + (out / "all").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(products_in(out / "all"),
            (std::vector<std::string>{"filtered.las", "filtered.pcd", "filtered.ply"}));

  const fs::path project = out / "las.agrimap.json";
  r = run_cli(run + (out / "las").string() + " --formats las,tif --save-project " +
              project.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(products_in(out / "las"), std::vector<std::string>{"filtered.las"});
  // The same bytes as the run that wrote every format.
  EXPECT_EQ(agrimap::test::read_bytes(out / "las/filtered.las"),
            agrimap::test::read_bytes(out / "all/filtered.las"));
  const auto saved = nlohmann::json::parse(agrimap::test::read_bytes(project));
  EXPECT_EQ(saved["formats"], nlohmann::json({"las", "tif"}));

  r = run_cli("run " + project.string() + " -q --out " + (out / "project").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(products_in(out / "project"), std::vector<std::string>{"filtered.las"});
  // --formats replaces the project's choice; PRODUCT.FORMAT names one product's files.
  r = run_cli("run " + project.string() + " -q --formats filtered.ply,filtered.pcd --out " +
              (out / "ply").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(products_in(out / "ply"), (std::vector<std::string>{"filtered.pcd", "filtered.ply"}));
}

TEST(CliFormats, BadNamesAreRefusedBeforeTheRun) {
  if (!fs::exists(kCloud)) GTEST_SKIP() << "../shared/data absent";
  const fs::path out = agrimap::test::cli_scratch("formats_bad");
  const std::string run =
      "run --pipeline cloud_preprocess --input " + kCloud + " --out " + out.string();
  auto r = run_cli(run + " --formats pcd,tiff");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: --formats 'tiff': unknown format 'tiff' (did you mean 'tif'?) "
            "(valid: pcd, ply, las, bag, pgm, tif, tum, csv, geojson)\n");
  r = run_cli(run + " --formats filterd.las");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: --formats 'filterd.las': 'filterd' is not exported (did you mean "
            "'filtered'?) (exports: filtered)\n");
  EXPECT_TRUE(products_in(out).empty());
  // A format the product's type lacks is found when it is written: the run fails naming it.
  r = run_cli(run + " -q --formats filtered.tif");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: product 'filtered' (point cloud) has no format 'tif' (its "
            "formats: pcd, ply, las)\n");
}

}  // namespace
