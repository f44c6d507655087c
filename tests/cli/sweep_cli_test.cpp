// `agrimap-cli sweep` (docs/cli.md): a 2x2 grid on the demo project against single runs,
// resuming (finished cells skipped, killed ones run again), bad --vary before any cell, the
// best project reproducing the best row, and the Slurm script run task by task.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::read_bytes;
using agrimap::test::run_cli;

const std::string kDemo = std::string(AGRIMAP_BINARY_DIR) + "/share/agrimap/demo/";
const std::string kGrid =
    " --vary map_resolution=0.05,0.1 --vary motion_filter_distance=0.1,0.3 --expect " + kDemo +
    "demo.expect.json -q";

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const fs::path& file) {  // no quoted fields in these tables
  std::istringstream in(read_bytes(file));
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.emplace_back();
    if (header.empty()) {
      header = fields;
      continue;
    }
    Row r;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) r[header[i]] = fields[i];
    rows.push_back(r);
  }
  return rows;
}

double metric(const fs::path& report, const std::string& name) {
  return nlohmann::json::parse(read_bytes(report))["metrics"].at(name).get<double>();
}

fs::file_time_type mtime(const fs::path& p) { return fs::last_write_time(p); }

class CliSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = agrimap::test::cli_scratch("sweep_grid");
    first_ = run_cli("sweep " + kDemo + "demo.agrimap.json" + kGrid + " --jobs 2 --out " +
                     out_.string());
  }
  static fs::path out_;
  static agrimap::test::CliResult first_;
};
fs::path CliSweep::out_;
agrimap::test::CliResult CliSweep::first_;

TEST_F(CliSweep, TheTableMatchesSingleRuns) {
  ASSERT_EQ(first_.code, 0) << first_.out << first_.err;
  EXPECT_NE(first_.err.find("sweep: 4 cells, 0 finished earlier, 4 to run, 2 at once"),
            std::string::npos)
      << first_.err;
  EXPECT_NE(first_.err.find("sweep: 4/4 cells done (0 failed), 0 running"), std::string::npos)
      << first_.err;
  const auto rows = read_csv(out_ / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].at("cell"), "greenhouse__map_resolution=0.05__motion_filter_distance=0.3");
  EXPECT_EQ(rows[2].at("map_resolution"), "0.1");
  EXPECT_EQ(rows[2].at("motion_filter_distance"), "0.1");
  for (const auto& r : rows) {
    EXPECT_EQ(r.at("state"), "done");
    EXPECT_EQ(r.at("input"), fs::canonical(kDemo + "greenhouse.bag").string());
    EXPECT_FALSE(r.at("ape_rmse").empty());
    EXPECT_EQ(r.at("run.frames"), "80");
  }
  // One cell again as a single run: the same numbers.
  const fs::path single = agrimap::test::cli_scratch("sweep_single");
  const auto r = run_cli("run " + kDemo +
                         "demo.agrimap.json -q --set map_resolution=0.1 --set "
                         "motion_filter_distance=0.3 --out " +
                         single.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double path = metric(single / "report.json", "trajectory.path_length_m");
  EXPECT_NEAR(std::stod(rows[3].at("trajectory.path_length_m")), path, 1e-9 * path);
  EXPECT_EQ(std::stod(rows[3].at("global_slam.nodes")),
            metric(single / "report.json", "global_slam.nodes"));
  // The settings differ: not one number copied four times.
  EXPECT_NE(rows[0].at("global_slam.nodes"), rows[1].at("global_slam.nodes"));
  for (const char* png : {"ape_rmse__map_resolution.png", "ape_rmse__motion_filter_distance.png",
                          "run.frames__map_resolution.png"}) {
    EXPECT_GT(fs::file_size(out_ / "plots" / png), 2000u) << png;
  }
}

TEST_F(CliSweep, TheBestProjectReproducesTheBestRow) {
  ASSERT_EQ(first_.code, 0) << first_.err;
  const auto rows = read_csv(out_ / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const Row* best = &rows[0];
  for (const auto& r : rows) {
    if (std::stod(r.at("ape_rmse")) < std::stod(best->at("ape_rmse"))) best = &r;
  }
  EXPECT_EQ(first_.out.rfind("best map_resolution=" + best->at("map_resolution") +
                                 " motion_filter_distance=" + best->at("motion_filter_distance") +
                                 ": ape_rmse ",
                             0),
            0u)
      << first_.out;
  const fs::path again = agrimap::test::cli_scratch("sweep_best");
  const auto r =
      run_cli("run " + (out_ / "best.agrimap.json").string() + " -q --out " + again.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double path = metric(again / "report.json", "trajectory.path_length_m");
  EXPECT_NEAR(std::stod(best->at("trajectory.path_length_m")), path, 1e-9 * path);
}

TEST_F(CliSweep, ARestartSkipsFinishedCellsAndRerunsKilledOnes) {
  ASSERT_EQ(first_.code, 0) << first_.err;
  const fs::path cells = out_ / "cells";
  const fs::path a = cells / "greenhouse__map_resolution=0.05__motion_filter_distance=0.1";
  const fs::path b = cells / "greenhouse__map_resolution=0.1__motion_filter_distance=0.1";
  const fs::path c = cells / "greenhouse__map_resolution=0.1__motion_filter_distance=0.3";
  const auto kept = mtime(c / "report.json");
  auto r = run_cli("sweep " + kDemo + "demo.agrimap.json" + kGrid + " --out " + out_.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 4 cells, 4 finished earlier, 0 to run"), std::string::npos) << r.err;
  EXPECT_EQ(mtime(c / "report.json"), kept);
  // A cell killed before its report, and one cut short while writing it: both run again.
  fs::remove(a / "report.json");
  const std::string whole = read_bytes(b / "report.json");
  std::ofstream(b / "report.json") << whole.substr(0, whole.size() / 2);
  r = run_cli("sweep " + kDemo + "demo.agrimap.json" + kGrid + " --out " + out_.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 4 cells, 2 finished earlier, 2 to run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sweep: 4/4 cells done (0 failed)"), std::string::npos) << r.err;
  EXPECT_EQ(read_bytes(b / "report.json").size() > whole.size() / 2, true);
  EXPECT_EQ(mtime(c / "report.json"), kept);
  EXPECT_EQ(read_csv(out_ / "sweep.csv").size(), 4u);
}

TEST(CliSweepUsage, BadVaryIsAUsageErrorBeforeAnyCell) {
  const fs::path out = agrimap::test::cli_scratch("sweep_bad");
  const std::string demo = kDemo + "demo.agrimap.json --out " + out.string() + " --vary ";
  auto r = run_cli("sweep " + demo + "map_resolutoin=0.05,0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("agrimap-cli: error: --vary map_resolutoin: unknown parameter for "
                       "pipeline 'afpcp' (did you mean 'map_resolution'?)\n"),
            std::string::npos)
      << r.err;
  r = run_cli("sweep " + demo + "map_resolution=0.05,fine");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("agrimap-cli: error: --vary map_resolution: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'fine'"), std::string::npos) << r.err;
  r = run_cli("sweep " + demo + "map_resolution=");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: --vary 'map_resolution=': expected key=v1,v2,..."),
            std::string::npos)
      << r.err;
  r = run_cli("sweep " + demo + "map_resolution=0.1,,0.2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("an empty value"), std::string::npos) << r.err;
  r = run_cli("sweep " + demo + "map_resolution=0.1 --inputs '/nonexistent/*.bag'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--inputs '/nonexistent/*.bag': matches no file"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "sweep.json"));  // nothing ran, nothing was written
  EXPECT_FALSE(fs::exists(out / "cells"));
}

TEST(CliSweepUsage, CtrlCCancelsWithExit130AndTheSameCommandResumes) {
  const fs::path out = agrimap::test::cli_scratch("sweep_cancel");
  const std::string args = kDemo + "demo.agrimap.json --vary motion_filter_distance=0.1,0.2,0.3 " +
                           "-q --jobs 1 --out " + out.string();
  // SIGINT once the first of three cells (each over a second) has started, not after a fixed
  // time (a loaded machine may take longer than that to load the plugins): the sweep stops
  // its cell and exits 130, as `run` does, and says how to resume (a sweep killed by the
  // signal would not).
  const std::string err = (out / "err.txt").string();
  const int status = std::system(
      ("sh -c 'env -u DISPLAY " + agrimap::test::kCli + " sweep " + args + " 2> " + err +
       " & pid=$!; for i in $(seq 1200); do ls " + (out / "cells").string() +
       "/*/cell.log >/dev/null 2>&1 && break; sleep 0.05; done; kill -INT $pid; wait $pid'")
          .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_bytes(out / "err.txt");
  EXPECT_NE(
      read_bytes(out / "err.txt").find(" of 3 cells finished; run the same command to resume\n"),
      std::string::npos)
      << read_bytes(out / "err.txt");
  const auto r = run_cli("sweep " + args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 3/3 cells done (0 failed)"), std::string::npos) << r.err;
  EXPECT_EQ(read_csv(out / "sweep.csv").size(), 3u);
}

TEST(CliSweepUsage, InputsRunEverySettingOnEveryRecordingWithItsOwnReference) {
  const fs::path dir = agrimap::test::cli_scratch("sweep_inputs");
  for (const char* name : {"east", "west"}) {  // two recordings, each with its ground truth
    fs::copy_file(kDemo + "greenhouse.bag", dir / (std::string(name) + ".bag"),
                  fs::copy_options::overwrite_existing);
    std::ofstream(dir / (std::string(name) + ".expect.json"))
        << R"({"agrimap_expect": 1, "reference": {"trajectory": ")" << kDemo
        << R"(ground_truth.tum", "align": "origin"}, "thresholds": {"ape_rmse_max": 1}})";
  }
  const auto r = run_cli(
      "sweep " + kDemo + "demo.agrimap.json --vary motion_filter_distance=0.1,0.3 --inputs '" +
      (dir / "*.bag").string() + "' --expect '" + (dir / "{stem}.expect.json").string() +
      "' -q --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv(dir / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].at("cell"), "east__motion_filter_distance=0.1");
  EXPECT_EQ(rows[2].at("cell"), "west__motion_filter_distance=0.1");
  EXPECT_EQ(rows[3].at("input"), (dir / "west.bag").string());
  ASSERT_FALSE(rows[3].at("ape_rmse").empty());
  EXPECT_EQ(rows[1].at("ape_rmse"), rows[3].at("ape_rmse"));  // the same bytes
  const bool second = std::stod(rows[1].at("ape_rmse")) < std::stod(rows[0].at("ape_rmse"));
  EXPECT_EQ(r.out.rfind(std::string("best motion_filter_distance=") + (second ? "0.3" : "0.1") +
                            ": ape_rmse ",
                        0),
            0u)
      << r.out;
  // A recording without its expectations file: found before any cell runs.
  const auto bad =
      run_cli("sweep " + kDemo + "demo.agrimap.json --vary motion_filter_distance=0.1" +
              " --expect '/nonexistent/{stem}.json' --out " + (dir / "bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("agrimap-cli: error: /nonexistent/greenhouse.json: no such file\n"),
            std::string::npos)
      << bad.err;
}

TEST(CliSweepSlurm, TheJobArrayRunsTheSameCellsAndCollectGathersThem) {
  const fs::path out = agrimap::test::cli_scratch("sweep_slurm");
  auto r = run_cli("sweep " + kDemo + "demo.agrimap.json --vary map_resolution=0.05,0.1 -q " +
                   "--jobs 3 --slurm --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string script = read_bytes(out / "sweep.slurm");
  EXPECT_NE(script.find("#SBATCH --array=0-1%3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("'--set' 'map_resolution=0.1'"), std::string::npos) << script;
  EXPECT_FALSE(fs::exists(out / "cells" / "greenhouse__map_resolution=0.1" / "report.json"));
  // What Slurm does for each array task, without Slurm.
  for (int task : {0, 1, 1}) {
    const int rc = std::system(("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " +
                                (out / "sweep.slurm").string() + " > " +
                                (out / ("task" + std::to_string(task) + ".txt")).string())
                                   .c_str());
    EXPECT_EQ(rc, 0) << task;
  }
  EXPECT_EQ(read_bytes(out / "task1.txt"),  // the second time: finished earlier
            "cell greenhouse__map_resolution=0.1 finished earlier\n");
  r = run_cli("sweep --collect " + out.string() + " --best run.frames:max -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "best map_resolution=0.05: run.frames 80 (max)\n");
  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].at("state"), "done");
  r = run_cli("sweep --collect " + out.string() + " --best run.frame");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--best run.frame: no cell measured it (did you mean 'run.frames'?)"),
            std::string::npos)
      << r.err;
}

}  // namespace
