// `agrimap-cli check`, the CI gate (docs/ci.md): exit codes, one line per threshold, the JUnit
// report and the Markdown summary, on the demo project against its ground truth.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::read_bytes;
using agrimap::test::run_cli;

const std::string kDemo = std::string(AGRIMAP_BINARY_DIR) + "/share/agrimap/demo/";

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CliCheck, TheDemoPassesItsExpectations) {
  const fs::path out = agrimap::test::cli_scratch("check_pass");
  const auto r = run_cli("check " + kDemo + "demo.agrimap.json --expect " + kDemo +
                         "demo.expect.json -q --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "pass "), 5) << r.out;
  EXPECT_NE(r.out.find("pass ape_rmse "), std::string::npos) << r.out;
  const std::string junit = read_bytes(out / "check.junit.xml");
  EXPECT_NE(junit.find("tests=\"6\" failures=\"0\""), std::string::npos) << junit;
  const std::string md = read_bytes(out / "check.md");
  EXPECT_EQ(md.rfind("# agrimap check: passed", 0), 0u) << md;
  EXPECT_NE(md.find("![The map of this run](map.png)"), std::string::npos);
  EXPECT_GT(fs::file_size(out / "map.png"), 100u);
}

TEST(CliCheck, AFailedThresholdFailsTheGateWithItsReason) {
  const fs::path out = agrimap::test::cli_scratch("check_fail");
  const fs::path expect = out.parent_path() / "strict.expect.json";
  std::ofstream(expect) << R"({"agrimap_expect": 1,
      "reference": {"trajectory": ")"
                        << kDemo << R"(ground_truth.tum", "align": "origin"},
      "thresholds": {"ape_rmse_max": 0.0001, "ape_rsme_max": 1, "run.frames_min": 1}})";
  const auto r = run_cli("check " + kDemo + "demo.agrimap.json --expect " + expect.string() +
                         " -q --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL ape_rmse "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("> 0.0001 (ape_rmse_max)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL ape_rsme_max: metric 'ape_rsme' was not measured (did you mean "
                       "'ape_rmse'?)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("pass run.frames 80 >= 1"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "agrimap-cli: error: 2 of 3 thresholds failed\n");
  const std::string junit = read_bytes(out / "check.junit.xml");
  EXPECT_NE(junit.find("tests=\"4\" failures=\"2\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("&gt; 0.0001"), std::string::npos) << junit;  // escaped
}

TEST(CliCheck, BadExpectationsAreUsageErrorsBeforeTheRun) {
  const fs::path dir = agrimap::test::cli_scratch("check_bad");
  auto r = run_cli("check " + kDemo + "demo.agrimap.json --expect /nonexistent.json --out " +
                   (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: /nonexistent.json: no such file\n");
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << R"({"agrimap_expect": 1, "thresholds": {"ape_rmse": 0.1}})";
  r = run_cli("check " + kDemo + "demo.agrimap.json --expect " + bad.string() + " --out " +
              (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: " + bad.string() +
                       ": thresholds: 'ape_rmse' must end in _max or _min\n");
  std::ofstream(bad) << R"({"agrimap_expect": 1, "refrence": {}, "thresholds": {"x_max": 1}})";
  r = run_cli("check " + kDemo + "demo.agrimap.json --expect " + bad.string() + " --out " +
              (dir / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown key 'refrence' (did you mean 'reference'?)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "o" / "report.json"));  // nothing ran
}

}  // namespace
