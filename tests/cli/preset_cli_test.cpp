// Presets through agrimap-cli: the shipped ones listed by `plugins --json`, a user's own from
// $XDG_CONFIG_HOME/agrimap/presets, `run --preset` under --set, and a saved project that
// records the preset's name with only what differs from it.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::run_cli;
using nlohmann::json;

// A 20 x 20 grid of points 5 cm apart as an ASCII PCD (no shared data needed).
fs::path write_grid_pcd(const fs::path& dir) {
  const fs::path path = dir / "grid.pcd";
  std::ofstream out(path);
  out << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 400\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 400\nDATA ascii\n";
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) out << 0.05 * i << " " << 0.05 * j << " 0\n";
  }
  return path;
}

const json* pipeline_of(const json& listing, const std::string& id) {
  for (const auto& plugin : listing["plugins"]) {
    for (const auto& p : plugin["pipelines"]) {
      if (p["id"] == id) return &p;
    }
  }
  return nullptr;
}

class PresetCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = agrimap::test::cli_scratch("presets");
    fs::create_directories(dir_ / "config" / "agrimap" / "presets");
    ::setenv("XDG_CONFIG_HOME", (dir_ / "config").c_str(), 1);
  }
  void TearDown() override { ::unsetenv("XDG_CONFIG_HOME"); }
  void user_preset(const std::string& file, const std::string& text) {
    std::ofstream(dir_ / "config" / "agrimap" / "presets" / file) << text;
  }
  fs::path dir_;
};

TEST_F(PresetCli, ListsTheShippedPresetsWithTheirValues) {
  const auto r = run_cli("plugins --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["failures"].empty()) << j["failures"].dump();
  const json* scan = pipeline_of(j, "cartographer2d_scan");
  ASSERT_NE(scan, nullptr);
  ASSERT_EQ((*scan)["presets"].size(), 2u) << (*scan)["presets"].dump();
  const json& one = (*scan)["presets"][0];
  const json& half = (*scan)["presets"][1];
  EXPECT_EQ(one["name"], "carmen-keyframes");
  EXPECT_EQ(half["name"], "carmen-keyframes-0.5deg");
  EXPECT_EQ(one["user"], false);
  EXPECT_EQ(one["parameters"]["likelihood_sigma"], 0.15);
  EXPECT_EQ(half["parameters"]["likelihood_sigma"], 0.075);
  EXPECT_EQ(half["parameters"]["csm_angular_window"], 90.0);
  EXPECT_EQ(one["parameters"]["match_score"], "likelihood");
}

TEST_F(PresetCli, AUserPresetRunsUnderSetAndIsRecordedInTheSavedProject) {
  user_preset("coarse.json", R"({"agrimap_preset": 1, "name": "coarse",
    "pipeline": "cloud_preprocess", "description": "10 cm voxels, no outlier removal",
    "parameters": {"voxel_size": 0.1, "outliers_enabled": false}})");
  user_preset("broken.json", R"({"agrimap_preset": 1, "name": "broken",
    "pipeline": "cloud_preprocess", "parameters": {"voxel_size": -1}})");
  const fs::path pcd = write_grid_pcd(dir_);
  const auto listing = run_cli("plugins --json");
  ASSERT_EQ(listing.code, 0) << listing.err;
  const json j = json::parse(listing.out);
  const json* pre = pipeline_of(j, "cloud_preprocess");
  ASSERT_NE(pre, nullptr);
  ASSERT_EQ((*pre)["presets"].size(), 1u);
  EXPECT_EQ((*pre)["presets"][0]["user"], true);
  ASSERT_EQ(j["failures"].size(), 1u);
  EXPECT_EQ(j["failures"][0]["reason"],
            (dir_ / "config" / "agrimap" / "presets" / "broken.json").string() +
                ": parameter 'voxel_size': must be at least 0 m");

  const std::string base = "run --pipeline cloud_preprocess --input " + pcd.string() + " -q";
  const fs::path a = dir_ / "a";
  auto r = run_cli(base + " --preset coarse --out " + a.string() + " --save-project " +
                   (dir_ / "a.agrimap.json").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: preset "), std::string::npos) << r.err;  // broken.json
  json rep = json::parse(agrimap::test::read_bytes(a / "report.json"));
  EXPECT_EQ(rep["parameters"]["voxel_size"], 0.1);
  EXPECT_EQ(rep["parameters"]["outliers_enabled"], false);
  const json saved = json::parse(agrimap::test::read_bytes(dir_ / "a.agrimap.json"));
  EXPECT_EQ(saved["preset"], "coarse");
  EXPECT_TRUE(saved["parameters"].empty()) << saved.dump();

  r = run_cli(base + " --preset coarse --set voxel_size=0.2 --out " + (dir_ / "b").string());
  ASSERT_EQ(r.code, 0) << r.err;
  rep = json::parse(agrimap::test::read_bytes(dir_ / "b" / "report.json"));
  EXPECT_EQ(rep["parameters"]["voxel_size"], 0.2);  // --set over the preset

  // The saved project replays the preset run byte for byte.
  r = run_cli("run " + (dir_ / "a.agrimap.json").string() + " -q --out " + (dir_ / "c").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(agrimap::test::read_bytes(a / "filtered.pcd"),
            agrimap::test::read_bytes(dir_ / "c" / "filtered.pcd"));
  EXPECT_NE(agrimap::test::read_bytes(a / "filtered.pcd"),
            agrimap::test::read_bytes(dir_ / "b" / "filtered.pcd"));

  r = run_cli(base + " --preset fine --out " + (dir_ / "d").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("agrimap-cli: error: --preset: pipeline 'cloud_preprocess' has no preset "
                       "'fine' (installed: coarse)"),
            std::string::npos)
      << r.err;
}

}  // namespace
