// End-to-end tests of agrimap-cli as a user runs it: exit codes, one-line errors, JSON
// listings, products and report.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Result = agrimap::test::CliResult;
using agrimap::test::kData;

fs::path scratch(const std::string& name) { return agrimap::test::cli_scratch(name); }

std::string slurp(const fs::path& p) { return agrimap::test::read_bytes(p); }

Result run(const std::string& args) { return agrimap::test::run_cli(args); }

TEST(Cli, PrintsItsVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("agrimap-cli 0."), std::string::npos) << r.out;
}

TEST(Cli, ListsPluginsWithEveryParameterField) {
  const Result r = run("plugins --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["failures"].empty()) << j["failures"].dump();
  const json* pre = nullptr;
  for (const auto& p : j["plugins"]) pre = p["id"] == "cloud_preprocess" ? &p : pre;
  ASSERT_NE(pre, nullptr) << r.out;
  for (const char* k : {"id", "version", "display_name", "paper_reference", "pipelines"}) {
    EXPECT_TRUE(pre->contains(k)) << k;
  }
  const json& pipe = (*pre)["pipelines"][0];
  EXPECT_EQ(pipe["id"], "cloud_preprocess");
  ASSERT_EQ(pipe["steps"].size(), 4u);
  EXPECT_EQ(pipe["steps"][0]["id"], "classes");
  EXPECT_EQ(pipe["steps"][2]["id"], "voxel");
  bool found_voxel = false;
  for (const auto& p : pipe["parameters"]) {
    for (const char* k :
         {"key", "label", "type", "default", "min", "max", "unit", "help", "affects"}) {
      EXPECT_TRUE(p.contains(k)) << p["key"] << " lacks " << k;
    }
    if (p["key"] == "voxel_size") {
      found_voxel = true;
      EXPECT_EQ(p["type"], "double");
      EXPECT_EQ(p["unit"], "m");
      EXPECT_EQ(p["affects"], json::array({"voxel"}));
    }
  }
  EXPECT_TRUE(found_voxel);
}

TEST(Cli, RunWritesProductsAndReport) {
  if (!fs::exists(kData + "/cloud3d/pcl/cturtle.pcd")) GTEST_SKIP() << "../shared/data absent";
  const fs::path out = scratch("run");
  const Result r = run("run --pipeline cloud_preprocess --input " + kData +
                       "/cloud3d/pcl/cturtle.pcd --set voxel_size=0.01 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "filtered.pcd"));
  const json rep = json::parse(slurp(out / "report.json"));
  EXPECT_EQ(rep["state"], "done");
  EXPECT_EQ(rep["pipeline"]["id"], "cloud_preprocess");
  EXPECT_DOUBLE_EQ(rep["parameters"]["voxel_size"].get<double>(), 0.01);
  ASSERT_EQ(rep["steps"].size(), 4u);
  for (const auto& s : rep["steps"]) EXPECT_EQ(s["executions"], 1) << s["id"];
  EXPECT_EQ(rep["products"][0]["file"], "filtered.pcd");
  EXPECT_EQ(rep["inputs"][0]["hash"].get<std::string>().rfind("xxh3:", 0), 0u);
}

TEST(Cli, TwoRunsGiveByteIdenticalProducts) {
  if (!fs::exists(kData + "/cloud3d/pcl/bun0.pcd")) GTEST_SKIP() << "../shared/data absent";
  const fs::path a = scratch("a"), b = scratch("b");
  const std::string args = "run --pipeline cloud_preprocess --input " + kData +
                           "/cloud3d/pcl/bun0.pcd --set voxel_size=0.002 -q --out ";
  ASSERT_EQ(run(args + a.string()).code, 0);
  ASSERT_EQ(run(args + b.string()).code, 0);
  EXPECT_EQ(slurp(a / "filtered.pcd"), slurp(b / "filtered.pcd"));
}

TEST(Cli, ErrorsAreOneLineNamingTheFileOrKey) {
  const fs::path out = scratch("errors");
  Result r =
      run("run --pipeline cloud_preprocess --input /nonexistent/x.pcd --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: /nonexistent/x.pcd: no such file\n");

  const std::string in = " --input " + kData + "/cloud3d/pcl/bun0.pcd --out " + out.string();
  r = run("run --pipeline cloud_preprocess --set voxel_size=-1" + in);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: parameter 'voxel_size': must be at least 0 m\n");
  r = run("run --pipeline cloud_preprocess --set voxelsize=1" + in);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: --set voxelsize: unknown parameter for pipeline "
            "'cloud_preprocess' (did you mean 'voxel_size'?)\n");
  r = run("run --pipeline no_such_pipeline" + in);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown pipeline 'no_such_pipeline'"), std::string::npos);

  const fs::path bad = out / "corrupt.json";
  std::ofstream(bad) << "{\"agrimap_project\": 1, \"pipeline\": {\"id\": \"cloud_preprocess\"},"
                        " \"inputs\": [], \"colour\": 3}";
  r = run("run " + bad.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: " + bad.string() + ": unknown key 'colour'\n");
}

TEST(Cli, RunsTheDemoProject) {
  const fs::path out = scratch("demo");
  const std::string project =
      std::string(AGRIMAP_BINARY_DIR) + "/share/agrimap/demo/demo.agrimap.json";
  const Result r = run("run " + project + " -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = json::parse(slurp(out / "report.json"));
  // The demo is an agrisim greenhouse recording mapped by AF-PCP (resources/demo).
  EXPECT_EQ(rep["parameters"]["deskew"], true);
  EXPECT_EQ(rep["parameters"]["min_height"], 0.5);
  for (const char* f : {"trajectory.tum", "map.pgm", "map.yaml", "map.tif"}) {
    EXPECT_GT(fs::file_size(out / f), 100u) << f;
  }
}

TEST(Cli, EvalTrajGivesTheKnownOffsetAndAlignsItAway) {
  const fs::path dir = scratch("eval");
  std::ofstream ref(dir / "ref.tum"), est(dir / "est.tum");
  for (int i = 0; i < 50; ++i) {
    ref << 100 + 0.1 * i << " " << 0.1 * i << " 0 0 0 0 0 1\n";
    est << 100 + 0.1 * i << " " << 0.1 * i << " 0.25 0 0 0 0 1\n";  // 0.25 m to the left
  }
  ref.close();
  est.close();
  const std::string args = "eval traj --ref " + (dir / "ref.tum").string() + " --est " +
                           (dir / "est.tum").string() + " --json";
  Result r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["associated"], 50);
  EXPECT_NEAR(j["ape"]["translation_m"]["mean"].get<double>(), 0.25, 1e-9);
  EXPECT_NEAR(j["rpe"]["translation_m"]["max"].get<double>(), 0.0, 1e-9);
  r = run(args + " --align se3");
  ASSERT_EQ(r.code, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_NEAR(j["ape"]["translation_m"]["max"].get<double>(), 0.0, 1e-6);
  r = run("eval traj --ref " + (dir / "ref.tum").string() + " --est /nonexistent.tum");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent.tum"), std::string::npos) << r.err;
  r = run(args + " --align banana");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("agrimap-cli: error: --align: ", 0), 0u) << r.err;
}

TEST(Cli, SimulatesAGreenhouseThatInfoDescribes) {
  const fs::path out = scratch("sim");
  Result r = run("simulate greenhouse --set duration=1 --set seed=3 -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"greenhouse.bag", "ground_truth.tum", "scene.json", "report.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  r = run("info " + (out / "greenhouse.bag").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("/rslidar_points"), std::string::npos);
  EXPECT_NE(r.out.find("PointCloud2"), std::string::npos);
  r = run("simulate nowhere --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown pipeline 'agrisim_nowhere'"), std::string::npos) << r.err;
}

}  // namespace
