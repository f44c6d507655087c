// Reproducible headless runs: a run saved as a project re-runs to byte-identical products,
// and a project whose input moved or changed is refused naming the input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::cli_scratch;
using agrimap::test::CliResult;
using agrimap::test::read_bytes;
using agrimap::test::run_cli;
using nlohmann::json;

// report.json without what legitimately differs between runs: timings.
json without_timings(json report) {
  report.erase("wall_time_s");
  report.erase("input_hash_ms");
  report.erase("export_ms");
  report["metrics"].erase("run.wall_time_s");  // docs/cli.md: the only metrics that differ
  report["metrics"].erase("run.frames_per_s");
  for (auto& s : report["steps"]) {
    s.erase("total_ms");
    s.erase("mean_ms");
  }
  return report;
}

// A 2 s simulated greenhouse, mapped by AF-PCP SLAM (trajectory + occupancy grid products).
TEST(CliRepro, SavedProjectRerunsToIdenticalBytes) {
  const fs::path dir = cli_scratch("repro");
  CliResult r = run_cli("simulate greenhouse --set duration=2 --set seed=11 -q --out " +
                        (dir / "sim").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path project = dir / "field.agrimap.json";
  r = run_cli("run --pipeline afpcp --input " + (dir / "sim" / "greenhouse.bag").string() +
              " -q --out " + (dir / "first").string() + " --save-project " + project.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const json saved = json::parse(read_bytes(project));
  EXPECT_EQ(saved["inputs"][0]["path"], "sim/greenhouse.bag");  // relative: the folder moves
  EXPECT_EQ(saved["inputs"][0]["hash"].get<std::string>().rfind("xxh3:", 0), 0u);
  EXPECT_EQ(saved["pipeline"]["id"], "afpcp");

  for (const char* out : {"A", "B"}) {
    r = run_cli("run " + project.string() + " -q --out " + (dir / out).string());
    ASSERT_EQ(r.code, 0) << out << ": " << r.err;
  }
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "A")) {
    const std::string name = entry.path().filename().string();
    const fs::path other = dir / "B" / name;
    ASSERT_TRUE(fs::exists(other)) << name;
    if (name == "report.json") {
      EXPECT_EQ(without_timings(json::parse(read_bytes(entry.path()))),
                without_timings(json::parse(read_bytes(other))));
      continue;
    }
    EXPECT_EQ(read_bytes(entry.path()), read_bytes(other)) << name << " differs between runs";
    ++compared;
  }
  // trajectory .tum .csv .geojson, map .pgm .yaml .tif
  EXPECT_EQ(compared, 6u);
  const json report = json::parse(read_bytes(dir / "A" / "report.json"));
  EXPECT_EQ(report["products"].size(), 6u);

  // Moved or changed inputs are refused, by name.
  fs::rename(dir / "sim" / "greenhouse.bag", dir / "sim" / "moved.bag");
  r = run_cli("run " + project.string() + " -q --out " + (dir / "C").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      r.err.rfind(
          "agrimap-cli: error: " + project.string() + ": input 'sim/greenhouse.bag' is missing", 0),
      0u)
      << r.err;
  fs::copy_file(dir / "sim" / "moved.bag", dir / "sim" / "greenhouse.bag");
  std::ofstream(dir / "sim" / "greenhouse.bag", std::ios::app) << "x";
  r = run_cli("run " + project.string() + " -q --out " + (dir / "C").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("agrimap-cli: error: " + project.string() +
                            ": input 'sim/greenhouse.bag' has changed since the project was saved",
                        0),
            0u)
      << r.err;
}

TEST(CliRepro, UnknownProjectKeysAreErrorsNamingTheKey) {
  const fs::path dir = cli_scratch("repro_keys");
  const fs::path p = dir / "p.json";
  const std::string head = R"({"agrimap_project": 1, "inputs": [], )";
  std::ofstream(p) << head << R"("pipeline": {"id": "cloud_preprocess", "colour": 2}})";
  CliResult r = run_cli("run " + p.string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown key 'colour'"), std::string::npos) << r.err;
  std::ofstream(p) << head
                   << R"("pipeline": {"id": "cloud_preprocess"}, "parameters": {"voxelsize": 1}})";
  r = run_cli("run " + p.string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("voxelsize"), std::string::npos) << r.err;
  std::ofstream(p) << R"({"agrimap_project": 1, "inputs": [{"path": "a.pcd", "sha": "x"}],
    "pipeline": {"id": "cloud_preprocess"}})";
  r = run_cli("run " + p.string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown key 'sha'"), std::string::npos) << r.err;
}

}  // namespace
