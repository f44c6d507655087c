// `agrimap-cli run PROJECT` applies the project's map edits before export: the edited map's
// bytes equal the unedited run's map with the same edits applied by core/edit, the same
// project run twice gives identical bytes, an edit that no longer applies is reported, and
// edits are not carried over to another recording.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "edit/edit_json.h"
#include "io/grid/grid_map_io.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using agrimap::OccupancyGrid;
namespace edit = agrimap::edit;

const std::string kCli = std::string(AGRIMAP_BINARY_DIR) + "/bin/agrimap-cli";
const std::string kBag = agrimap::test::shared_data("bags/ccny_laser_scan_matcher_demo.bag");

fs::path scratch(const std::string& name) {
  return agrimap::test::scratch_dir("agrimap_edit_run_test", name);
}

struct Result {
  int code;
  std::string err;
};

Result run(const std::string& args) {
  const fs::path err = scratch("stderr") / "err.txt";
  const std::string cmd = "env -u DISPLAY " + kCli + " " + args + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, agrimap::test::read_bytes(err)};
}

const std::vector<edit::Edit>& edits() {
  static const std::vector<edit::Edit> e = {
      {"map",
       edit::StrokeEdit{{{-1.0, -1.0}, {0.0, -1.5}, {1.0, -1.0}}, 0.2, edit::CellValue::kOccupied}},
      {"map", edit::LineEdit{{0.0, -3.0}, {0.0, 0.0}, 0.0, edit::CellValue::kFree}},
      {"map", edit::RowGapEdit{{{-4.0, -4.0}, {4.0, -4.0}, {4.0, 1.0}, {-4.0, 1.0}}, 0.3, 0.0}},
      {"nope", edit::StrokeEdit{{{0.0, 0.0}}, 0.1, edit::CellValue::kFree}}};
  return e;
}

fs::path write_project(const fs::path& dir, const std::vector<edit::Edit>& with) {
  agrimap::pipeline::Project p;
  p.inputs = {{kBag, ""}};
  p.pipeline_id = "cartographer2d_scan";
  p.pipeline_version = 1;
  edit::set_project_edits(p, with);
  const fs::path path = dir / "p.agrimap.json";
  EXPECT_TRUE(agrimap::pipeline::save_project(p, path.string()).ok());
  return path;
}

// The grid map_server would load from a run's map.pgm + map.yaml (trinary values).
OccupancyGrid load_map(const fs::path& dir) {
  auto image = agrimap::io::read_pgm((dir / "map.pgm").string());
  EXPECT_TRUE(image.ok()) << image.error();
  const std::string yaml = agrimap::test::read_bytes(dir / "map.yaml");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(yaml, m, std::regex(R"(resolution: ([-0-9.e]+))")));
  agrimap::GridGeometry g;
  g.resolution = std::stod(m[1]);
  EXPECT_TRUE(std::regex_search(
      yaml, m, std::regex(R"(origin: \[([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+)\])")));
  g.origin = agrimap::Pose2{std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
  g.width = image->width;
  g.height = image->height;
  OccupancyGrid grid = OccupancyGrid::make(g);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      grid.at(x, y) = agrimap::io::nav2_occupancy(
          image->pixels[static_cast<std::size_t>(g.height - 1 - y) * g.width + x]);
    }
  }
  return grid;
}

TEST(EditRun, ProjectEditsReachTheExportedMap) {
  if (!fs::exists(kBag)) GTEST_SKIP() << "shared data absent: " << kBag;
  const fs::path plain_dir = scratch("plain"), a = scratch("a"), b = scratch("b");
  const fs::path plain = write_project(plain_dir, {});
  const fs::path edited = write_project(scratch("project"), edits());
  Result r = run("run " + plain.string() + " -q --out " + (plain_dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("run " + edited.string() + " -q --out " + a.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("agrimap-cli: warning: edit 4 (stroke on 'nope'): does not apply: the run "
                       "made no product 'nope'"),
            std::string::npos)
      << r.err;
  const fs::path saved = scratch("saved") / "saved.agrimap.json";
  r = run("run " + edited.string() + " -q --out " + b.string() + " --save-project " +
          saved.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // --save-project keeps the project's edits, in order and exactly.
  const auto edits_of = [](const fs::path& project) {
    return nlohmann::json::parse(agrimap::test::read_bytes(project)).at("edits");
  };
  EXPECT_EQ(edits_of(saved), edits_of(edited));
  EXPECT_EQ(edits_of(saved).size(), edits().size());
  // The same project twice: the same bytes.
  const std::string map_a = agrimap::test::read_bytes(a / "map.pgm");
  ASSERT_FALSE(map_a.empty());
  EXPECT_EQ(map_a, agrimap::test::read_bytes(b / "map.pgm"));
  EXPECT_EQ(agrimap::test::read_bytes(a / "map.tif"), agrimap::test::read_bytes(b / "map.tif"));
  // Edits change the map, not the trajectory.
  EXPECT_NE(map_a, agrimap::test::read_bytes(plain_dir / "out" / "map.pgm"));
  EXPECT_EQ(agrimap::test::read_bytes(a / "trajectory.csv"),
            agrimap::test::read_bytes(plain_dir / "out" / "trajectory.csv"));

  // Independently: the unedited map with the edits applied here gives the same image.
  OccupancyGrid expected = load_map(plain_dir / "out");
  std::size_t changed = 0;
  for (std::size_t i = 0; i + 1 < edits().size(); ++i) {
    const auto result = edit::apply_edit(edits()[i].op, expected);
    EXPECT_GT(result.covered, 0u) << "edit " << i;
    changed += result.changes.size();
  }
  EXPECT_GT(changed, 100u);
  auto pgm = agrimap::io::format_pgm(expected);
  ASSERT_TRUE(pgm.ok()) << pgm.error();
  EXPECT_EQ(*pgm, map_a);
  // And the edited cells read back as edited: the stroke's middle is occupied, the line free.
  const OccupancyGrid got = load_map(a);
  EXPECT_EQ(got.value_at({0.0, -1.5}), 100);
  EXPECT_EQ(got.value_at({0.01, -2.5}), 0);
}

// Edits name the cells and stamps of the recording they were made on: `run PROJECT --input
// OTHER` (a sweep's cell on another recording) leaves them out and says so, while the
// project's own recording given again keeps them.
TEST(EditRun, EditsStayWithTheRecordingTheyWereMadeOn) {
  if (!fs::exists(kBag)) GTEST_SKIP() << "shared data absent: " << kBag;
  const fs::path other = scratch("other") / "other.bag";
  fs::copy_file(kBag, other, fs::copy_options::overwrite_existing);
  const fs::path edited = write_project(scratch("project2"), edits());
  const fs::path own = scratch("own"), moved = scratch("moved"), plain = scratch("plain2");
  Result r = run("run " + edited.string() + " --input " + kBag + " -q --out " + own.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("not applied to"), std::string::npos) << r.err;
  r = run("run " + edited.string() + " --input " + other.string() + " -q --out " + moved.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("agrimap-cli: warning: the project's 4 edits were made on " + kBag +
                       ": not applied to " + other.string() + "\n"),
            std::string::npos)
      << r.err;
  r = run("run " + write_project(scratch("plain_project"), {}).string() + " --input " +
          other.string() + " -q --out " + plain.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string unedited = agrimap::test::read_bytes(plain / "map.pgm");
  ASSERT_FALSE(unedited.empty());
  EXPECT_EQ(agrimap::test::read_bytes(moved / "map.pgm"), unedited);
  EXPECT_NE(agrimap::test::read_bytes(own / "map.pgm"), unedited);
}

TEST(EditRun, BadEditsStopTheRunNamingTheKey) {
  // The input is checked before the edits: without the bag the error would name it instead.
  if (!fs::exists(kBag)) GTEST_SKIP() << "shared data absent: " << kBag;
  const fs::path dir = scratch("bad");
  const fs::path path = dir / "bad.agrimap.json";
  std::ofstream(path) << R"({"agrimap_project": 1, "inputs": [{"path": ")" << kBag
                      << R"("}], "pipeline": {"id": "cartographer2d_scan"},
      "edits": [{"kind": "stroke", "product": "map", "value": "occupied", "radius": 0.1,
                 "points": [[0, 0]], "size": 3}]})";
  const Result r = run("run " + path.string() + " -q --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: " + path.string() + ": edits[0]: unknown key 'size'\n");
}

}  // namespace
