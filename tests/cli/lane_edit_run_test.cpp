// `agrimap-cli run PROJECT` replays lane-graph edits on uav_lanes' products (agrisim's 0.1 ha
// berry scene): an edge of the first lane blocked re-routes that lane around it, the other
// lanes stay as re-planned without it; the files list the edits; the same project twice gives the
// same bytes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "edit/edit_json.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
namespace edit = agrimap::edit;
using json = nlohmann::json;
using V = Eigen::Vector2d;

const std::string kCli = std::string(AGRIMAP_BINARY_DIR) + "/bin/agrimap-cli";

fs::path scratch(const std::string& name) {
  return agrimap::test::scratch_dir("agrimap_lane_edit_run_test", name);
}

int run(const std::string& args, std::string* err = nullptr) {
  const fs::path err_file = scratch("stderr") / "err.txt";
  const std::string cmd = "env -u DISPLAY " + kCli + " " + args + " 2>" + err_file.string();
  const int status = std::system(cmd.c_str());
  if (err) *err = agrimap::test::read_bytes(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path write_project(const fs::path& dir, const std::string& las,
                       const std::vector<edit::Edit>& edits) {
  agrimap::pipeline::Project p;
  p.inputs = {{las, ""}};
  p.pipeline_id = "uav_lanes";
  p.pipeline_version = 1;
  edit::set_project_edits(p, edits);
  const fs::path path = dir / "p.agrimap.json";
  EXPECT_TRUE(agrimap::pipeline::save_project(p, path.string()).ok());
  return path;
}

json read_json(const fs::path& path) { return json::parse(agrimap::test::read_bytes(path)); }

std::vector<V> line(const json& feature) {
  std::vector<V> out;
  for (const auto& c : feature["geometry"]["coordinates"]) out.emplace_back(c[0], c[1]);
  return out;
}

double distance_to(const std::vector<V>& poly, const V& p) {
  double d = 1e300;
  for (const auto& q : poly) d = std::min(d, (q - p).norm());
  return d;
}

TEST(LaneEditRun, ABlockedEdgeReroutesTheLaneByteIdentically) {
  const fs::path sim = scratch("berry");
  std::string err;
  ASSERT_EQ(run("simulate uav --set area_ha=0.1 -q --out " + sim.string(), &err), 0) << err;
  const std::string las = (sim / "uav.las").string();
  const fs::path plain = scratch("plain");
  ASSERT_EQ(
      run("run " + write_project(plain, las, {}).string() + " -q --out " + (plain / "out").string(),
          &err),
      0)
      << err;
  const json lanes0 = read_json(plain / "out" / "lanes.geojson");
  const json graph0 = read_json(plain / "out" / "lane_graph.geojson");
  ASSERT_GE(lanes0["features"].size(), 3u);
  const std::vector<V> first = line(lanes0["features"][0]);
  ASSERT_GT(first.size(), 10u);

  // The graph edge on the first lane nearest its middle.
  std::map<std::uint64_t, V> nodes;
  for (const auto& f : graph0["features"]) {
    if (f["geometry"]["type"] == "Point") {
      nodes[f["properties"]["id"]] =
          V(f["geometry"]["coordinates"][0], f["geometry"]["coordinates"][1]);
    }
  }
  const V middle = first[first.size() / 2];
  V from = V::Zero(), to = V::Zero();
  double best = 1e300;
  for (const auto& f : graph0["features"]) {
    if (!f["properties"].contains("startid")) continue;
    const V a = nodes.at(f["properties"]["startid"]), b = nodes.at(f["properties"]["endid"]);
    if (distance_to(first, a) > 0.15 || distance_to(first, b) > 0.15) continue;
    const double d = (0.5 * (a + b) - middle).norm();
    if (d < best) best = d, from = a, to = b;
  }
  ASSERT_LT(best, 2.0) << "no graph edge on the first lane";

  const std::vector<edit::Edit> edits = {
      {"lane_graph", edit::LaneEdit{edit::LaneBlockEdge{from, to, true}, 0.05}},
      {"lane_graph", edit::LaneEdit{edit::LaneMoveNode{{-500.0, -500.0}, {0.0, 0.0}}, 0.3}}};
  const fs::path project = write_project(scratch("project"), las, edits);
  // The baseline of the same planner: the edge reopened (a no-op), so the lanes are re-planned
  // on the run's graph.
  const fs::path replanned = scratch("replanned");
  const edit::Edit reopen{"lane_graph", edit::LaneEdit{edit::LaneBlockEdge{from, to, false}, 0.05}};
  ASSERT_EQ(run("run " + write_project(replanned, las, {reopen}).string() + " -q --out " +
                    (replanned / "out").string(),
                &err),
            0)
      << err;
  const json lanes_r = read_json(replanned / "out" / "lanes.geojson");
  const fs::path a = scratch("a"), b = scratch("b");
  ASSERT_EQ(run("run " + project.string() + " -q --out " + a.string(), &err), 0) << err;
  EXPECT_NE(err.find("warning: edit 2 (lane_move_node on 'lane_graph'): does not apply: no "
                     "lane-graph node within 0.300000 m of (-500.00, -500.00)"),
            std::string::npos)
      << err;
  ASSERT_EQ(run("run " + project.string() + " -q --out " + b.string(), &err), 0) << err;
  for (const char* f : {"lane_graph.geojson", "lanes.geojson", "lanes.csv", "lane_graph_edges.csv",
                        "lane_graph_nodes.csv"}) {
    const std::string bytes = agrimap::test::read_bytes(a / f);
    EXPECT_FALSE(bytes.empty()) << f;
    EXPECT_EQ(bytes, agrimap::test::read_bytes(b / f)) << f;
  }

  // Provenance: the applied edit, in both GeoJSON files; the blocked edge in both directions.
  const json graph1 = read_json(a / "lane_graph.geojson");
  const json lanes1 = read_json(a / "lanes.geojson");
  const json applied = json::array({edit::edit_to_json(edits[0])});
  EXPECT_EQ(graph1["properties"]["edits"], applied);
  EXPECT_EQ(lanes1["properties"]["edits"], applied);
  int blocked = 0;
  for (const auto& f : graph1["features"]) {
    blocked +=
        f["properties"].contains("metadata") && f["properties"]["metadata"].value("blocked", false);
  }
  EXPECT_EQ(blocked, 2);
  EXPECT_EQ(graph1["features"].size(), graph0["features"].size());

  // Re-planned on the run's graph, the lanes follow the run's own (planned on the 0.1 m ridge
  // cells; on the graph's ~1 m nodes they are ~3 m shorter, the ridge's zigzag cut).
  ASSERT_EQ(lanes_r["features"].size(), lanes0["features"].size());
  for (std::size_t i = 0; i < lanes0["features"].size(); ++i) {
    const std::vector<V> own = line(lanes0["features"][i]);
    for (const V& p : line(lanes_r["features"][i])) {
      ASSERT_LT(distance_to(own, p), 0.6) << "lane " << i;
    }
  }
  // Every lane that took the blocked edge now goes around it (longer, off the edge's middle),
  // the first one among them; the others are the baseline's.
  ASSERT_EQ(lanes1["features"].size(), lanes0["features"].size());
  const auto uses = [&](const std::vector<V>& poly) {
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
      if (((poly[i] - from).norm() < 1e-6 && (poly[i + 1] - to).norm() < 1e-6) ||
          ((poly[i] - to).norm() < 1e-6 && (poly[i + 1] - from).norm() < 1e-6)) {
        return true;
      }
    }
    return false;
  };
  ASSERT_TRUE(uses(line(lanes_r["features"][0])));
  int rerouted = 0;
  for (std::size_t i = 0; i < lanes0["features"].size(); ++i) {
    const json &base = lanes_r["features"][i], &edited = lanes1["features"][i];
    if (!uses(line(base))) {
      EXPECT_EQ(edited["geometry"], base["geometry"]) << "lane " << i;
      continue;
    }
    ++rerouted;
    const double len_r = base["properties"]["length_m"], len1 = edited["properties"]["length_m"];
    std::printf("lane %zu: %.2f m re-planned, %.2f m with the edge blocked\n", i, len_r, len1);
    EXPECT_FALSE(uses(line(edited))) << "lane " << i;
    EXPECT_GT(len1, len_r + 0.5) << "lane " << i;
    EXPECT_GT(distance_to(line(edited), 0.5 * (from + to)), 0.5) << "lane " << i;
  }
  EXPECT_LT(rerouted, static_cast<int>(lanes0["features"].size()) / 2);  // not all of them
}

}  // namespace
