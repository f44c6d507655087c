// `agrimap-cli eval map|lanes|ground` on constructed files whose metrics are known by hand,
// and `eval ground` on a real LAS file against itself.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using agrimap::test::CliResult;
using agrimap::test::run_cli;
using nlohmann::json;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A 4 x 2 Nav2 map, 1 m cells, origin (0, 0). Image row 0 is the top (y 1..2):
//   top    free occ  free free
//   bottom occ  free occ  free
// and a label raster (ESRI ASCII grid, top row first; 1 drivable, 3 crops):
//   top    3 1 1 3
//   bottom 3 1 3 1
// Non-drivable positive: TP 2 (bottom 0, 2), FP 1 (top 1), TN 3, FN 2 (top 0, 3).
fs::path make_map_case() {
  const fs::path dir = agrimap::test::cli_scratch("eval_map");
  const unsigned char pixels[8] = {254, 0, 254, 254, 0, 254, 0, 254};
  std::string pgm = "P5\n4 2\n255\n";
  pgm.append(reinterpret_cast<const char*>(pixels), 8);
  write(dir / "map.pgm", pgm);
  write(dir / "map.yaml",
        "image: map.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n");
  write(dir / "labels.asc",
        "ncols 4\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n3 1 1 3\n3 1 3 1\n");
  write(dir / "rows.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "row 1"},
     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 1], [0, 1], [0, 0]]]}}]})");
  return dir;
}

TEST(CliEval, MapAgainstLabelsGivesTable3Metrics) {
  const fs::path dir = make_map_case();
  const CliResult r = run_cli("eval map --map " + (dir / "map.yaml").string() + " --labels " +
                              (dir / "labels.asc").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json l = json::parse(r.out)["labels"];
  EXPECT_EQ(l["confusion"], json({{"tp", 2}, {"fp", 1}, {"tn", 3}, {"fn", 2}}));
  EXPECT_EQ(l["evaluated_cells"], 8);
  EXPECT_NEAR(l["accuracy"].get<double>(), 5.0 / 8.0, 1e-12);
  EXPECT_NEAR(l["precision"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(l["recall"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(l["f1"].get<double>(), 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(l["f2"].get<double>(), 10.0 / 19.0, 1e-12);
  EXPECT_NEAR(l["iou_non_drivable"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(l["iou_drivable"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(l["miou"].get<double>(), 0.45, 1e-12);
  EXPECT_NEAR(l["rmse"].get<double>(), std::sqrt(3.0 / 8.0), 1e-12);

  // Text output carries the same numbers.
  const CliResult text = run_cli("eval map --map " + (dir / "map.yaml").string() + " --labels " +
                                 (dir / "labels.asc").string());
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("accuracy 0.6250  mIoU 0.4500  F1 0.5714  F2 0.5263  RMSE 0.6124"),
            std::string::npos)
      << text.out;
}

TEST(CliEval, MapCropRowFromGeoJsonAndFlagsAgree) {
  const fs::path dir = make_map_case();
  const std::string map = " --map " + (dir / "map.yaml").string();
  CliResult r = run_cli("eval map" + map + " --rows " + (dir / "rows.geojson").string() +
                        " --row '0,0 4,0 4,1 0,1' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json rows = json::parse(r.out)["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["name"], "row 1");
  EXPECT_EQ(rows[1]["name"], "row_0");
  for (const auto& row : rows) {
    EXPECT_EQ(row["occupied_cells"], 2);  // bottom cells 0 and 2
    EXPECT_EQ(row["polygon_cells"], 4);
    EXPECT_NEAR(row["row_length_m"].get<double>(), 3.0, 1e-9);  // bins 0..2
    EXPECT_NEAR(row["max_gap_m"].get<double>(), 1.0, 1e-9);     // bin 1
    EXPECT_NEAR(row["polygon_length_m"].get<double>(), 4.0, 1e-9);
  }
  r = run_cli("eval map" + map);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: eval map needs --labels RASTER and/or --rows GEOJSON / --row "
            "POLYGON\n");
  r = run_cli("eval map" + map + " --row '0,0 4,0'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: --row: '0,0 4,0': a row polygon needs at least 3 vertices\n");
  r = run_cli("eval map --map " + (dir / "none.yaml").string() + " --row '0,0 1,0 1,1'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "agrimap-cli: error: " + (dir / "none.yaml").string() + ": no such file\n");
  r = run_cli("eval map" + map + " --labels " + (dir / "labels.asc").string() +
              " --label-codes 1=drivable,3=banana");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("agrimap-cli: error: --label-codes: '3=banana': expected code=class", 0),
            0u)
      << r.err;
}

// A 10 m path 0.7 m beside a reference lane, over labels that are drivable below y = 1 and
// obstacle above: the 1 m tool's buffer (a 10 x 1 m rectangle plus a 0.5 m disc) reaches
// 0.2 m into the obstacle. (Buffer edges fall between the 2 cm raster's cell centres.)
TEST(CliEval, LanesGiveMaeRmseAndRaoc) {
  const fs::path dir = agrimap::test::cli_scratch("eval_lanes");
  std::string csv = "stamp,x,y,z\n";
  for (int i = 0; i <= 10; ++i) csv += std::to_string(i) + "," + std::to_string(i) + ",0.7,0\n";
  write(dir / "path.csv", csv);
  write(dir / "ref.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "lane"},
     "geometry": {"type": "LineString", "coordinates": [[0, 0], [10, 0]]}}]})");
  write(dir / "labels.asc",
        "ncols 12\nnrows 3\nxllcorner -1\nyllcorner -1\ncellsize 1\n"
        "5 5 5 5 5 5 5 5 5 5 5 5\n1 1 1 1 1 1 1 1 1 1 1 1\n1 1 1 1 1 1 1 1 1 1 1 1\n");
  const CliResult r = run_cli("eval lanes --path " + (dir / "path.csv").string() + " --ref " +
                              (dir / "ref.geojson").string() + " --tool-width 1.0 --labels " +
                              (dir / "labels.asc").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["deviation"]["mae_m"].get<double>(), 0.7, 1e-9);
  EXPECT_NEAR(j["deviation"]["rmse_m"].get<double>(), 0.7, 1e-9);
  EXPECT_EQ(j["deviation"]["samples"], 101);
  const double segment = 0.25 * std::acos(0.6) - 0.3 * std::sqrt(0.16);  // r = 0.5, d = 0.3
  const double buffer = 10.0 + M_PI * 0.25, collision = 2.0 + segment;
  EXPECT_NEAR(j["raoc"]["covered_area_m2"].get<double>(), buffer, 0.01 * buffer);
  EXPECT_NEAR(j["raoc"]["collision_area_m2"].get<double>(), collision, 0.01 * collision);
  EXPECT_NEAR(j["raoc"]["raoc"].get<double>(), collision / buffer, 0.003);
  EXPECT_NEAR(j["raoc"]["raoc_percent"].get<double>(), 100.0 * j["raoc"]["raoc"].get<double>(),
              1e-9);

  CliResult e = run_cli("eval lanes --path " + (dir / "path.csv").string() + " --tool-width 1");
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(e.err,
            "agrimap-cli: error: rAoC needs both --tool-width W (> 0 m) and --labels RASTER\n");
  write(dir / "bad.csv", "x,y\n1,2\n3,oops\n");
  e = run_cli("eval lanes --path " + (dir / "bad.csv").string() + " --ref " +
              (dir / "ref.geojson").string());
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(e.err, "agrimap-cli: error: " + (dir / "bad.csv").string() + ":3: bad number 'oops'\n");
}

// Ten points, true ground 0..5, predicted ground 0..3 and 6: TP 4, FN 2, FP 1, TN 3.
TEST(CliEval, GroundFromOnePcdWithTwoLabelFields) {
  const fs::path dir = agrimap::test::cli_scratch("eval_ground");
  std::string pcd =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z label pred\nSIZE 4 4 4 4 1\nTYPE F F F U U\n"
      "COUNT 1 1 1 1 1\nWIDTH 10\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 10\nDATA ascii\n";
  for (int i = 0; i < 10; ++i) {
    pcd += std::to_string(i) + " 0 0 " + (i <= 5 ? "1" : "0") + " " +
           (i <= 3 || i == 6 ? "1" : "0") + "\n";
  }
  write(dir / "labels.pcd", pcd);
  const std::string file = (dir / "labels.pcd").string();
  CliResult r =
      run_cli("eval ground --pred " + file + " --pred-field pred --truth-field label --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["counts"], json({{"tp", 4}, {"fp", 1}, {"tn", 3}, {"fn", 2}}));
  EXPECT_NEAR(j["precision"].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(j["recall"].get<double>(), 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(j["ap"].get<double>(), 0.7, 1e-12);
  EXPECT_EQ(j["points"], 10);

  r = run_cli("eval ground --pred " + file);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("needs --pred-field and --truth-field"), std::string::npos) << r.err;
  r = run_cli("eval ground --pred " + file + " --pred-field colour --truth-field label");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "agrimap-cli: error: " + file + ": no field 'colour' (fields: x y z label pred)\n");
}

TEST(CliEval, GroundOfARealLasFileAgainstItselfIsPerfect) {
  const std::string las = agrimap::test::shared_data("aerial/autzen-thin.las");
  if (!fs::exists(las)) GTEST_SKIP() << las << " absent";
  const CliResult r = run_cli("eval ground --pred " + las + " --truth " + las + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["precision"], 1.0);
  EXPECT_EQ(j["recall"], 1.0);
  EXPECT_EQ(j["ap"], 1.0);
  EXPECT_GT(j["counts"]["tp"].get<int>(), 0);
  EXPECT_GT(j["counts"]["tn"].get<int>(), 0);
  EXPECT_EQ(j["predicted"]["field"], "classification");
  EXPECT_EQ(j["predicted"]["ground_classes"], json::array({2}));
}

}  // namespace
