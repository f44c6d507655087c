// agrimap-cli's usage errors (first-contact issue, items 12-14): CLI11's parse errors in the
// documented form and exit code 2, "did you mean" for names, bad --out and export names found
// before a run, and the run's figures in report.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::kData;
using agrimap::test::run_cli;

const std::string kError = "agrimap-cli: error: ";

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(CliUsage, ParseErrorsAreOneDocumentedLineWithExitCode2) {
  auto r = run_cli("run --pipeline cloud_preprocess --input x.pcd");  // no --out
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError + "--out is required")) << r.err;
  r = run_cli("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError + "unknown subcommand 'frobnicate'\n")) << r.err;
  r = run_cli("rn --out /tmp/x");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError + "unknown subcommand 'rn' (did you mean 'run'?)\n"))
      << r.err;
  r = run_cli("");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError)) << r.err;
  r = run_cli("run --no-such-flag --out /tmp/x");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError)) << r.err;
  // Help and version are not errors.
  EXPECT_EQ(run_cli("--help").code, 0);
  r = run_cli("run --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--preset"), std::string::npos) << r.out;
}

TEST(CliUsage, MisspelledNamesGetASuggestion) {
  const fs::path out = agrimap::test::cli_scratch("usage_names");
  const std::string in = " --input " + kData + "/cloud3d/pcl/bun0.pcd --out " + out.string();
  auto r = run_cli("run --pipeline cloud_preprocss" + in);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown pipeline 'cloud_preprocss' (did you mean 'cloud_preprocess'?)"),
            std::string::npos)
      << r.err;
  r = run_cli("run --pipeline cloud_preprocess --set voxelsize=1" + in);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("(did you mean 'voxel_size'?)"), std::string::npos) << r.err;
}

TEST(CliUsage, BadOutputsAreFoundBeforeTheRun) {
  const fs::path dir = agrimap::test::cli_scratch("usage_out");
  const std::string cloud = kData + "/cloud3d/pcl/bun0.pcd";
  if (!fs::exists(cloud)) GTEST_SKIP() << "../shared/data absent";
  const fs::path file = dir / "a_file";
  std::ofstream(file) << "keep me";
  auto r =
      run_cli("run --pipeline cloud_preprocess -q --input " + cloud + " --out " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, kError + "--out " + file.string() + ": is a file, not a folder\n");
  EXPECT_EQ(agrimap::test::read_bytes(file), "keep me");
  r = run_cli("run --pipeline cloud_preprocess -q --input " + cloud + " --out /proc/agrimap");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(starts_with(r.err, kError + "--out /proc/agrimap: cannot create the folder"))
      << r.err;
  // A project whose export list has a typo: refused before anything runs or is written.
  const fs::path project = dir / "typo.agrimap.json";
  std::ofstream(project) << R"({"agrimap_project": 1, "inputs": [{"path": ")" << cloud
                         << R"("}], "pipeline": {"id": "cloud_preprocess"},
                             "exports": ["filterd"]})";
  const fs::path out = dir / "typo_out";
  r = run_cli("run " + project.string() + " -q --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("export 'filterd': pipeline 'cloud_preprocess' makes no such product "
                       "(did you mean 'filtered'?)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "report.json"));
}

TEST(CliUsage, SlamReportsCarryTheRunsFigures) {
  const fs::path out = agrimap::test::cli_scratch("usage_metrics");
  const std::string project =
      std::string(AGRIMAP_BINARY_DIR) + "/share/agrimap/demo/demo.agrimap.json";
  const auto r = run_cli("run " + project + " -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "report.json");
  const auto metrics = nlohmann::json::parse(in)["metrics"];
  EXPECT_GT(metrics.at("run.frames").get<double>(), 10.0);
  EXPECT_GT(metrics.at("run.wall_time_s").get<double>(), 0.0);
  EXPECT_GT(metrics.at("global_slam.nodes").get<double>(), 5.0);
  EXPECT_GE(metrics.at("global_slam.submaps").get<double>(), 1.0);
  EXPECT_GE(metrics.at("global_slam.loop_closures").get<double>(), 0.0);
  EXPECT_EQ(metrics.at("trajectory.poses").get<double>(), metrics.at("run.frames").get<double>());
  EXPECT_GT(metrics.at("trajectory.path_length_m").get<double>(), 1.0);
}

}  // namespace
